#include "mato/control/centroidal_mpc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mato/core/error.hpp"

namespace mato::control {

using namespace layout;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Tangents t1, t2 completing the unit normal n to a right-handed frame.
void tangents(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 seed = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = (seed - seed.dot(n) * n).normalized();
  t2 = n.cross(t1);
}
}  // namespace

CentroidalState CentroidalMpcSettings::state_weights() const {
  CentroidalState w = CentroidalState::Zero();
  w.segment<3>(kMomentum) = linear_momentum_weight;
  w.segment<3>(kAngularMomentum) = angular_momentum_weight;
  w.segment<3>(kBasePosition) = position_weight;
  w.segment<3>(kBaseOrientation) = orientation_weight;
  for (int j = 0; j < kNumJoints; ++j) {
    w[kJointPosition + j] = joint_position_weight[static_cast<std::size_t>(j % kJointsPerLeg)];
    w[kJointVelocity + j] = joint_velocity_weight[static_cast<std::size_t>(j % kJointsPerLeg)];
  }
  return w;
}

CentroidalInput CentroidalMpcSettings::input_weights() const {
  CentroidalInput w;
  w.segment<kNumJoints>(kForces).setConstant(force_weight);
  w.segment<kNumJoints>(kJointAcceleration).setConstant(joint_acceleration_weight);
  return w;
}

CentroidalMpc::CentroidalMpc(const model::Model& model,
                             std::array<model::FrameIndex, kNumLegs> foot_frames,
                             CentroidalMpcSettings settings)
    : model_(model), data_(model), feet_(foot_frames), settings_(std::move(settings)),
      state_weights_(settings_.state_weights()), input_weights_(settings_.input_weights()),
      reference_(static_cast<std::size_t>(settings_.horizon + 1)),
      steps_(static_cast<std::size_t>(settings_.horizon)),
      x_ref_(static_cast<std::size_t>(settings_.horizon), CentroidalState::Zero()),
      u_ref_(static_cast<std::size_t>(settings_.horizon), CentroidalInput::Zero()),
      contacts_(static_cast<std::size_t>(settings_.horizon)), condenser_(settings_.horizon),
      problem_(num_variables(), num_constraints()), workspace_(num_variables(), num_constraints()),
      result_(num_variables(), num_constraints()) {
  ensure(model.nv == 6 + kNumJoints, "MPC: model '{}' has {} velocity dofs, expected {}",
         model.name, model.nv, 6 + kNumJoints);
  ensure(settings_.time_step > 0.0, "MPC: time_step must be > 0, got {}", settings_.time_step);
  ensure(settings_.friction > 0.0, "MPC: friction must be > 0, got {}", settings_.friction);
  ensure(
      settings_.min_normal_force >= 0.0 && settings_.max_normal_force > settings_.min_normal_force,
      "MPC: normal force bounds [{}, {}] N are not 0 <= min < max", settings_.min_normal_force,
      settings_.max_normal_force);
  ensure(settings_.max_joint_acceleration > 0.0, "MPC: max_joint_acceleration must be > 0");
  ensure((state_weights_.array() >= 0.0).all() && state_weights_.allFinite(),
         "MPC: state weights must be finite and >= 0");
  ensure((input_weights_.array() > 0.0).all() && input_weights_.allFinite(),
         "MPC: input weights must be finite and > 0 (they keep P definite)");
}

void CentroidalMpc::build(const Plan& plan, const ReferenceClock& clock, const ConfigVector& q,
                          const VelocityVector& v) {
  const int n = settings_.horizon;
  const double dt = settings_.time_step;
  for (int i = 0; i <= n; ++i) {
    sample_reference(plan, clock, i * dt, reference_[static_cast<std::size_t>(i)], scratch_);
  }
  build_from_reference(q, v);
}

void CentroidalMpc::build(const ReferencePoint& stand, const ConfigVector& q,
                          const VelocityVector& v) {
  for (ReferencePoint& r : reference_) r = stand;
  build_from_reference(q, v);
}

void CentroidalMpc::build_from_reference(const ConfigVector& q, const VelocityVector& v) {
  const int n = settings_.horizon;
  const double dt = settings_.time_step;
  centroidal_state(model_, data_, q, v, reference_[0].rpy, x0_);
  for (int i = 0; i < n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const ReferencePoint& now = reference_[ii];
    linearize(model_, data_, now.knot.q, now.rpy, now.knot.feet, steps_[ii]);
    contacts_[ii] = now.knot.contacts;
    CentroidalInput& u = u_ref_[ii];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      u.segment<3>(kForces + 3 * leg) = contacts_[ii][static_cast<std::size_t>(leg)]
                                            ? Vec3(now.knot.forces.col(leg))
                                            : Vec3::Zero();
    }
    u.segment<kNumJoints>(kJointAcceleration) = now.joint_acceleration;

    const ReferencePoint& next = reference_[ii + 1];
    CentroidalState& x = x_ref_[ii];
    x.segment<6>(kMomentum) = next.knot.h;
    x.segment<3>(kBasePosition) = next.knot.q.head<3>();
    x.segment<3>(kBaseOrientation) = next.rpy;
    x.segment<kNumJoints>(kJointPosition) = next.knot.q.tail<kNumJoints>();
    x.segment<kNumJoints>(kJointVelocity) = next.knot.v.tail<kNumJoints>();
    x.segment<3>(kGravity) = model_.gravity;
  }
  condenser_.condense(steps_, dt, x0_, x_ref_, u_ref_, state_weights_, input_weights_, problem_.P,
                      problem_.q);
  set_constraints();
}

void CentroidalMpc::set_constraints() {
  const int n = settings_.horizon;
  const double mu = settings_.friction;
  problem_.C.setZero();
  for (int s = 0; s < n; ++s) {
    const auto ss = static_cast<std::size_t>(s);
    const int col = kInputSize * s;
    problem_.x_min.segment<kNumJoints>(col + kJointAcceleration)
        .setConstant(-settings_.max_joint_acceleration);
    problem_.x_max.segment<kNumJoints>(col + kJointAcceleration)
        .setConstant(settings_.max_joint_acceleration);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int row = kRowsPerStep * s + kRowsPerLeg * leg;
      const int var = col + kForces + 3 * leg;
      if (!contacts_[ss][static_cast<std::size_t>(leg)]) {
        problem_.x_min.segment<3>(var).setZero();
        problem_.x_max.segment<3>(var).setZero();
        problem_.l.segment<kRowsPerLeg>(row).setConstant(-kInf);
        problem_.u.segment<kRowsPerLeg>(row).setConstant(kInf);
        continue;
      }
      problem_.x_min.segment<3>(var).setConstant(-kInf);
      problem_.x_max.segment<3>(var).setConstant(kInf);
      Vec3 normal = Vec3::UnitZ();
      if (settings_.terrain) {
        const Vec3 foot = reference_[ss].knot.feet.col(leg);
        normal = settings_.terrain->normal(foot.x(), foot.y());
      }
      Vec3 t1, t2;
      tangents(normal, t1, t2);
      problem_.C.block<1, 3>(row + 0, var) = (t1 - mu * normal).transpose();
      problem_.C.block<1, 3>(row + 1, var) = (-t1 - mu * normal).transpose();
      problem_.C.block<1, 3>(row + 2, var) = (t2 - mu * normal).transpose();
      problem_.C.block<1, 3>(row + 3, var) = (-t2 - mu * normal).transpose();
      problem_.C.block<1, 3>(row + 4, var) = normal.transpose();
      problem_.l.segment<4>(row).setConstant(-kInf);
      problem_.u.segment<4>(row).setZero();
      problem_.l[row + 4] = settings_.min_normal_force;
      // The cap, or the plan's own normal force where that is larger: the plan's forces are
      // within the motors' limits (the whole-body planner's constraints, mato check), and a push
      // off capped below them leaves the robot without the momentum the flight needs.
      const double planned = normal.dot(reference_[ss].knot.forces.col(leg));
      problem_.u[row + 4] = std::max(settings_.max_normal_force, planned);
    }
  }
}

qp::Status CentroidalMpc::solve_built() {
  const qp::Status status =
      warm_ ? qp::solve(problem_, settings_.qp, result_.active, workspace_, result_)
            : qp::solve(problem_, settings_.qp, workspace_, result_);
  warm_ = status == qp::Status::Solved;
  return status;
}

qp::Status CentroidalMpc::solve(const Plan& plan, const ReferenceClock& clock,
                                const ConfigVector& q, const VelocityVector& v) {
  build(plan, clock, q, v);
  return solve_built();
}

qp::Status CentroidalMpc::solve(const ReferencePoint& stand, const ConfigVector& q,
                                const VelocityVector& v) {
  build(stand, q, v);
  return solve_built();
}

void CentroidalMpc::predict(const VecX& u, std::vector<CentroidalState>& states) const {
  const int n = settings_.horizon;
  ensure(u.size() == num_variables(), "predict: u has {} entries, expected {}", u.size(),
         num_variables());
  states.resize(static_cast<std::size_t>(n));
  CentroidalState x = x0_;
  for (int i = 0; i < n; ++i) {
    CentroidalState next;
    discrete_step(steps_[static_cast<std::size_t>(i)], settings_.time_step, x,
                  u.segment<kInputSize>(kInputSize * i), next);
    states[static_cast<std::size_t>(i)] = next;
    x = next;
  }
}

}  // namespace mato::control
