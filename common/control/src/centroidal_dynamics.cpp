#include "mato/control/centroidal_dynamics.hpp"

#include <Eigen/LU>

#include "mato/control/orientation.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/spatial.hpp"

namespace mato::control {

using namespace layout;

void linearize(const model::Model& model, model::Data& data, const ConfigVector& q_ref,
               const Vec3& rpy_ref, const LegVectors& feet_ref, StepLinearization& out) {
  const MatX& A = model::centroidal_momentum_matrix(model, data, q_ref);
  const Mat6 Ab = A.leftCols<6>();
  const Mat6 Ab_inv = Ab.partialPivLu().inverse();
  Mat6 Tb = Mat6::Identity();
  Tb.bottomRightCorner<3, 3>() = rpy_rate_from_angular_velocity(rpy_ref);
  out.Ah.noalias() = Tb * Ab_inv;
  out.Aj.noalias() = out.Ah * A.rightCols<kNumJoints>();
  out.mass = data.mass;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out.F.block<3, 3>(0, 3 * leg).setIdentity();
    out.F.block<3, 3>(3, 3 * leg) = model::skew<double>(feet_ref.col(leg) - data.com);
  }
}

void continuous_dynamics(const StepLinearization& lin, MatX& H, MatX& G) {
  H.setZero(kStateSize, kStateSize);
  G.setZero(kStateSize, kInputSize);
  H.block<3, 3>(kMomentum, kGravity) = lin.mass * Mat3::Identity();
  H.block<6, 6>(kBasePosition, kMomentum) = lin.Ah;
  H.block<6, kNumJoints>(kBasePosition, kJointVelocity) = -lin.Aj;
  H.block<kNumJoints, kNumJoints>(kJointPosition, kJointVelocity).setIdentity();
  G.block<6, kNumJoints>(kMomentum, kForces) = lin.F;
  G.block<kNumJoints, kNumJoints>(kJointVelocity, kJointAcceleration).setIdentity();
}

void discrete_dynamics(const StepLinearization& lin, double dt, MatX& Hd, MatX& Gd) {
  // exp([H G; 0 0] dt) = I + [H G] dt + [H^2 HG] dt^2 / 2 (the cubic term vanishes).
  MatX H, G;
  continuous_dynamics(lin, H, G);
  Hd = MatX::Identity(kStateSize, kStateSize) + dt * H + 0.5 * dt * dt * H * H;
  Gd = dt * G + 0.5 * dt * dt * H * G;
}

void discrete_step(const StepLinearization& lin, double dt, const CentroidalState& x,
                   const CentroidalInput& u, CentroidalState& x_next) {
  const auto h = x.segment<6>(kMomentum);
  const auto qd = x.segment<kNumJoints>(kJointVelocity);
  const auto f = u.segment<kNumJoints>(kForces);
  const auto a = u.segment<kNumJoints>(kJointAcceleration);
  Vec6 h_rate = lin.F * f;  // dh/dt, constant over the step
  h_rate.head<3>() += lin.mass * x.segment<3>(kGravity);
  x_next = x;
  x_next.segment<6>(kMomentum) += dt * h_rate;
  x_next.segment<6>(kBasePosition) +=
      dt * (lin.Ah * h - lin.Aj * qd) + 0.5 * dt * dt * (lin.Ah * h_rate - lin.Aj * a);
  x_next.segment<kNumJoints>(kJointPosition) += dt * qd + 0.5 * dt * dt * a;
  x_next.segment<kNumJoints>(kJointVelocity) += dt * a;
}

void centroidal_state(const model::Model& model, model::Data& data, const ConfigVector& q,
                      const VelocityVector& v, const Vec3& rpy_hint, CentroidalState& x) {
  x.segment<6>(kMomentum) = model::centroidal_momentum(model, data, q, v);
  x.segment<3>(kBasePosition) = q.head<3>();
  const Quat orientation(q[6], q[3], q[4], q[5]);
  x.segment<3>(kBaseOrientation) = unwrap_rpy_near(rpy_from_quaternion(orientation), rpy_hint);
  x.segment<kNumJoints>(kJointPosition) = q.tail<kNumJoints>();
  x.segment<kNumJoints>(kJointVelocity) = v.tail<kNumJoints>();
  x.segment<3>(kGravity) = model.gravity;
}

}  // namespace mato::control
