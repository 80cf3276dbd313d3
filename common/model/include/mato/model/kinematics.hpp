#pragma once
// Forward kinematics and frame queries.
//
// Writes data.liMi, data.oMi (and data.v, data.a: body twists and spatial accelerations in the
// body frames). v and a are in the world-frame base convention of model.hpp (a = dv/dt); they
// are converted to body-frame quantities here, at the boundary.
#include "mato/model/fwd.hpp"

namespace mato::model {

template <typename S>
void forward_kinematics(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q);
template <typename S>
void forward_kinematics(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                        const ConstVecRef<S>& v);
template <typename S>
void forward_kinematics(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                        const ConstVecRef<S>& v, const ConstVecRef<S>& a);

// data.oMf for every frame, from data.oMi (call forward_kinematics first).
template <typename S> void update_frame_placements(const ModelTpl<S>& model, DataTpl<S>& data);

// Frame in world, from data.oMi.
template <typename S>
SE3T<S> frame_placement(const ModelTpl<S>& model, const DataTpl<S>& data, FrameIndex frame);

// World-aligned frame twist: linear = velocity of the frame origin (world), angular = angular
// velocity (world). Needs forward_kinematics(q, v).
template <typename S>
MotionT<S> frame_velocity(const ModelTpl<S>& model, const DataTpl<S>& data, FrameIndex frame);

// World-aligned classical acceleration: linear = acceleration of the frame origin (world),
// angular = angular acceleration (world). Needs forward_kinematics(q, v, a).
template <typename S>
MotionT<S> frame_classical_acceleration(const ModelTpl<S>& model, const DataTpl<S>& data,
                                        FrameIndex frame);

}  // namespace mato::model
