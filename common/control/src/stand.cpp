#include "mato/control/stand.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "mato/control/orientation.hpp"
#include "mato/model/center_of_mass.hpp"

namespace mato::control {

StandReferenceMaker::StandReferenceMaker(const model::Model& model, std::array<model::FrameIndex, kNumLegs> foot_frames)
    : model_(model), data_(model), kin_(model, foot_frames) {}

double StandReferenceMaker::make(const Plan& plan, const ConfigVector& q, ReferencePoint& out) {
  plan.sample(plan.end_time() + 1.0, end_);  // the last knot at rest
  const motion::TrajectoryKnot& last = end_.knot;
  const bool gravity = model_.gravity.norm() > 1e-9;

  out = end_;
  out.plan_time = plan.end_time();
  out.knot.v.setZero();
  out.knot.h.setZero();
  out.knot.tau.setZero();
  out.joint_acceleration.setZero();
  out.knot.forces.setZero();

  kin_.update(q);
  if (!gravity) {
    // Nothing to stand on: the plan's final pose, its CoM where the robot's is.
    const Vec3 com_now = model::center_of_mass(model_, data_, q);
    const Vec3 com_ref = model::center_of_mass(model_, data_, out.knot.q);
    out.knot.q.head<3>() += com_now - com_ref;
    kin_.update(out.knot.q);
    for (int leg = 0; leg < kNumLegs; ++leg) out.knot.feet.col(leg) = kin_.foot(leg);
    out.knot.com = com_now;
    return 0.0;
  }

  // Ground height under the plan's final stance feet (their mean), for feet it had in the air.
  double ground = 0.0;
  int planned_down = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (last.contacts[static_cast<std::size_t>(leg)]) {
      ground += last.feet(2, leg);
      ++planned_down;
    }
  }
  LegVectors footholds;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    footholds.col(leg) = kin_.foot(leg);
    if (last.contacts[static_cast<std::size_t>(leg)]) {
      footholds(2, leg) = last.feet(2, leg);
    } else if (planned_down > 0) {
      footholds(2, leg) = ground / planned_down;
    }
  }
  out.knot.contacts.fill(true);
  out.knot.feet = footholds;
  // The base over the support as the plan's final base was over its footholds.
  const Vec3 shift = footholds.rowwise().mean() - last.feet.rowwise().mean();
  out.knot.q.head<3>() = last.q.head<3>() + shift;

  // Joints: Newton on each leg from the plan's last joints (the same leg posture family).
  double worst = 0.0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    kin_.update(out.knot.q);
    worst = 0.0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 error = footholds.col(leg) - kin_.foot(leg);
      worst = std::max(worst, error.norm());
      const Eigen::PartialPivLU<Mat3> lu(kin_.leg_jacobian(leg));
      if (std::abs(lu.determinant()) < 1e-9) continue;  // singular (a straight leg): keep
      Vec3 step = lu.solve(error);
      const double n = step.norm();
      if (n > 0.3) step *= 0.3 / n;  // rad: stay near the start
      out.knot.q.segment<kJointsPerLeg>(7 + kJointsPerLeg * leg) += step;
    }
    if (worst < 1e-6) break;
  }
  // Clamped to the joint limits the model has. to the joint limits the model has.
  for (int j = 0; j < kNumJoints; ++j) {
    const double lo = model_.lower_position_limit[7 + j], hi = model_.upper_position_limit[7 + j];
    if (std::isfinite(lo) && std::isfinite(hi) && lo < hi) out.knot.q[7 + j] = std::clamp(out.knot.q[7 + j], lo, hi);
  }
  kin_.update(out.knot.q);
  for (int leg = 0; leg < kNumLegs; ++leg) out.knot.feet.col(leg) = kin_.foot(leg);
  out.knot.com = model::center_of_mass(model_, data_, out.knot.q);

  // The weight on the feet, no moment about the CoM: least-norm f_z with
  // sum f = m |g|, sum (p - c)_x f = 0, sum (p - c)_y f = 0.
  const double weight = data_.mass * model_.gravity.norm();
  Eigen::Matrix<double, 3, kNumLegs> A;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    A(0, leg) = 1.0;
    A(1, leg) = out.knot.feet(0, leg) - out.knot.com.x();
    A(2, leg) = out.knot.feet(1, leg) - out.knot.com.y();
  }
  const Mat3 AAt = A * A.transpose();
  Eigen::Matrix<double, kNumLegs, 1> fz = Eigen::Matrix<double, kNumLegs, 1>::Constant(weight / kNumLegs);
  if (std::abs(AAt.determinant()) > 1e-12) fz = A.transpose() * AAt.partialPivLu().solve(Vec3(weight, 0.0, 0.0));
  fz = fz.cwiseMax(0.0);
  const Vec3 up = -model_.gravity.normalized();
  for (int leg = 0; leg < kNumLegs; ++leg) out.knot.forces.col(leg) = fz[leg] * up;
  out.rpy = unwrap_rpy_near(rpy_from_quaternion(out.knot.orientation()), end_.rpy);
  return worst;
}

}  // namespace mato::control
