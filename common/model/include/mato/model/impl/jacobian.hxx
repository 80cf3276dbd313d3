#pragma once
#include "mato/model/impl/kinematics.hxx"
#include "mato/model/jacobian.hpp"

namespace mato::model {

namespace detail {

// Writes the first `rows` (3 or 6) rows of the world-aligned Jacobian of a point rigidly
// attached to `body` at world position p.
template <typename S>
void point_jacobian_rows(const ModelTpl<S>& model, const DataTpl<S>& data, BodyIndex body,
                         const Vec3T<S>& p, int rows, MatRef<S> J) {
  J.setZero();
  // Base: dp/dt moves the point one-to-one; omega moves it by omega x (p - p_base).
  const Vec3T<S> r = p - data.oMi[0].translation;
  J.template block<3, 3>(0, 0).setIdentity();
  J.template block<3, 3>(0, 3) = -skew(r);
  if (rows == 6) J.template block<3, 3>(3, 3).setIdentity();
  for (BodyIndex j = body; j > 0; j = model.parents[j]) {
    const int col = model.idx_v[j];
    const Vec3T<S> axis = data.oMi[j].rotation * model.joint_axes[j];
    if (model.joint_types[j] == JointType::Prismatic) {
      J.template block<3, 1>(0, col) = axis;
    } else {
      J.template block<3, 1>(0, col) = axis.cross(p - data.oMi[j].translation);
      if (rows == 6) J.template block<3, 1>(3, col) = axis;
    }
  }
}

}  // namespace detail

template <typename S>
void frame_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, FrameIndex frame,
                    MatRef<S> J) {
  ensure(J.rows() == 6 && J.cols() == model.nv, "frame_jacobian: J is {}x{}, expected 6x{}",
         J.rows(), J.cols(), model.nv);
  const FrameTpl<S>& f = model.frames.at(static_cast<std::size_t>(frame));
  detail::point_jacobian_rows(model, data, f.body, data.oMi[f.body].act(f.placement.translation), 6,
                              J);
}

template <typename S>
void frame_point_jacobian(const ModelTpl<S>& model, const DataTpl<S>& data, FrameIndex frame,
                          MatRef<S> J) {
  ensure(J.rows() == 3 && J.cols() == model.nv, "frame_point_jacobian: J is {}x{}, expected 3x{}",
         J.rows(), J.cols(), model.nv);
  const FrameTpl<S>& f = model.frames.at(static_cast<std::size_t>(frame));
  detail::point_jacobian_rows(model, data, f.body, data.oMi[f.body].act(f.placement.translation), 3,
                              J);
}

template <typename S>
Vec6T<S> frame_acceleration_bias(const ModelTpl<S>& model, DataTpl<S>& data,
                                 const ConstVecRef<S>& q, const ConstVecRef<S>& v,
                                 FrameIndex frame) {
  data.scratch_nv.setZero();
  forward_kinematics(model, data, q, v, data.scratch_nv);
  return frame_classical_acceleration(model, data, frame).vector();
}

}  // namespace mato::model
