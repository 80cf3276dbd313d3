#include "mato/control/inverse_dynamics.hpp"

#include <Eigen/LU>

#include "mato/core/error.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::control {

InverseDynamics::InverseDynamics(const model::Model& model,
                                 std::array<model::FrameIndex, kNumLegs> foot_frames)
    : model_(model), data_(model), foot_frames_(foot_frames) {
  ensure(model.nv == 6 + kNumJoints,
         "inverse dynamics: model '{}' has {} velocity dofs, expected {}", model.name, model.nv,
         6 + kNumJoints);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    point_forces_[static_cast<std::size_t>(leg)].frame = foot_frames[static_cast<std::size_t>(leg)];
  }
}

const JointVector& InverseDynamics::compute(const ConfigVector& q, const VelocityVector& v,
                                            const LegVectors& forces, const JointVector& a) {
  model::forward_kinematics(model_, data_, q);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    feet_.col(leg) =
        model::frame_placement(model_, data_, foot_frames_[static_cast<std::size_t>(leg)])
            .translation;
  }
  A_ = model::centroidal_momentum_matrix(model_, data_, q);
  const Vec3 com = data_.com;
  const double mass = data_.mass;
  const Vec6 bias = model::centroidal_momentum_bias(model_, data_, q, v);

  Vec6 hdot = Vec6::Zero();
  hdot.head<3>() = mass * model_.gravity;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    hdot.head<3>() += forces.col(leg);
    hdot.tail<3>() += (feet_.col(leg) - com).cross(Vec3(forces.col(leg)));
  }
  const Vec6 rhs = hdot - A_.rightCols<kNumJoints>() * a - bias;
  const Mat6 Ab = A_.leftCols<6>();
  acceleration_.head<6>() = Ab.partialPivLu().solve(rhs);
  acceleration_.tail<kNumJoints>() = a;

  for (int leg = 0; leg < kNumLegs; ++leg) {
    point_forces_[static_cast<std::size_t>(leg)].force = forces.col(leg);
  }
  const VecX& tau = model::rnea(model_, data_, q, v, acceleration_,
                                std::span<const model::PointForce>(point_forces_));
  base_residual_ = tau.head<6>();
  torque_ = tau.tail<kNumJoints>();
  return torque_;
}

}  // namespace mato::control
