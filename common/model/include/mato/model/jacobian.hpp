#pragma once
// Frame Jacobians in the world-aligned convention: J v = [velocity of the frame origin (world);
// angular velocity (world)], with v in the world-frame base convention of model.hpp.
#include "mato/model/fwd.hpp"

namespace mato::model {

// 6 x nv. Needs forward_kinematics(q). Columns of joints that do not move the frame are zero.
template <typename S>
void frame_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, FrameIndex frame,
                    MatRef<S> J);

// 3 x nv: the linear rows of frame_jacobian (the point Jacobian of the frame origin).
template <typename S>
void frame_point_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, FrameIndex frame,
                          MatRef<S> J);

// dJ/dt v for the frame, world-aligned [linear; angular]: the classical acceleration of the
// frame when dv/dt = 0. Runs forward_kinematics(q, v, 0) on data. For many frames at one
// state, call forward_kinematics(q, v, 0) once and frame_classical_acceleration per frame.
template <typename S>
Vec6T<S> frame_acceleration_bias(const ModelTpl<S>& model, DataTpl<S>& data,
                                 const ConstVecRef<S>& q, const ConstVecRef<S>& v,
                                 FrameIndex frame);

}  // namespace mato::model
