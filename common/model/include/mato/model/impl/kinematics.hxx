#pragma once
#include "mato/model/impl/configuration.hxx"
#include "mato/model/impl/joint.hxx"
#include "mato/model/kinematics.hpp"

namespace mato::model {

template <typename S>
void forward_kinematics(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q) {
  data.oMi[0] = detail::base_placement(model, q);
  data.liMi[0] = data.oMi[0];
  for (int i = 1; i < model.nbodies; ++i) {
    detail::joint_transform(model, i, q[model.idx_q[i]], data.liMi[i]);
    data.oMi[i] = data.oMi[model.parents[i]] * data.liMi[i];
  }
}

template <typename S>
void forward_kinematics(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                        const ConstVecRef<S>& v) {
  check_sizes(model, "v", v.size(), model.nv);
  forward_kinematics(model, data, q);
  data.v[0] = detail::base_twist_local(data.oMi[0], v);
  for (int i = 1; i < model.nbodies; ++i) {
    data.v[i] = data.liMi[i].act_inv(data.v[model.parents[i]]) +
                detail::joint_motion(model, i, v[model.idx_v[i]]);
  }
}

template <typename S>
void forward_kinematics(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                        const ConstVecRef<S>& v, const ConstVecRef<S>& a) {
  check_sizes(model, "a", a.size(), model.nv);
  forward_kinematics(model, data, q, v);
  data.a[0] = detail::base_acceleration_local(data.oMi[0], data.v[0], a);
  for (int i = 1; i < model.nbodies; ++i) {
    const int iv = model.idx_v[i];
    data.a[i] = data.liMi[i].act_inv(data.a[model.parents[i]]) +
                detail::joint_motion(model, i, a[iv]) +
                detail::joint_bias(model, i, data.v[i], v[iv]);
  }
}

template <typename S> void update_frame_placements(const ModelTpl<S>& model, DataTpl<S>& data) {
  for (std::size_t k = 0; k < model.frames.size(); ++k) {
    const FrameTpl<S>& frame = model.frames[k];
    data.oMf[k] = data.oMi[frame.body] * frame.placement;
  }
}

template <typename S>
SE3T<S> frame_placement(const ModelTpl<S>& model, const DataTpl<S>& data, FrameIndex frame) {
  const FrameTpl<S>& f = model.frames.at(static_cast<std::size_t>(frame));
  return data.oMi[f.body] * f.placement;
}

template <typename S>
MotionT<S> frame_velocity(const ModelTpl<S>& model, const DataTpl<S>& data, FrameIndex frame) {
  const FrameTpl<S>& f = model.frames.at(static_cast<std::size_t>(frame));
  const MotionT<S> local = f.placement.act_inv(data.v[f.body]);
  const Mat3T<S> rotation = data.oMi[f.body].rotation * f.placement.rotation;
  return {rotation * local.linear, rotation * local.angular};
}

template <typename S>
MotionT<S> frame_classical_acceleration(const ModelTpl<S>& model, const DataTpl<S>& data,
                                        FrameIndex frame) {
  const FrameTpl<S>& f = model.frames.at(static_cast<std::size_t>(frame));
  const MotionT<S> vel = f.placement.act_inv(data.v[f.body]);
  const MotionT<S> acc = f.placement.act_inv(data.a[f.body]);
  const Mat3T<S> rotation = data.oMi[f.body].rotation * f.placement.rotation;
  return {rotation * (acc.linear + vel.angular.cross(vel.linear)), rotation * acc.angular};
}

}  // namespace mato::model
