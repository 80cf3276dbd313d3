#include "mato/check/check.hpp"

#include <algorithm>
#include <cmath>

#include "mato/check/contact_checks.hpp"
#include "mato/check/dynamics_checks.hpp"
#include "mato/check/force_checks.hpp"
#include "mato/check/impulse_checks.hpp"
#include "mato/check/joint_checks.hpp"
#include "mato/core/error.hpp"

namespace mato::check {

CheckResult check_schedule(const CheckModel& cm, const motion::Trajectory& trajectory) {
  CheckResult out = make_result(CheckKind::Schedule, Sense::AtMost, "knots");
  const int n = cm.spec.knot_count();
  const int m = static_cast<int>(trajectory.size());
  int mismatched = std::abs(n - m);  // knots one side has and the other not
  int first = mismatched > 0 ? std::min(n, m) : -1;
  for (int k = 0; k < std::min(n, m); ++k) {
    const motion::TrajectoryKnot& knot = trajectory.knots[static_cast<std::size_t>(k)];
    // Half a microsecond: the grid is k * time_step, the stored times its decimal round trip.
    const bool same = knot.contacts == cm.spec.contacts_at_knot(k) &&
                      std::abs(knot.time - cm.spec.knot_time(k)) <= 5e-7;
    if (!same) {
      ++mismatched;
      if (first < 0) first = k;
    }
  }
  const int at = std::max(first, 0);
  const double t = at < m ? trajectory.knots[static_cast<std::size_t>(at)].time : 0.0;
  out.consider(mismatched, 0.0, at, t, first < 0 ? "" : "first differing knot");
  return out;
}

CheckReport check_plan(const CheckModel& cm, CheckData& data,
                       const motion::Trajectory& trajectory) {
  ensure(trajectory.robot.empty() || trajectory.robot == cm.config.robot,
         "check: plan '{}' is for robot '{}', the model is '{}'", trajectory.motion,
         trajectory.robot, cm.config.robot);
  compute_kinematics(cm, data, trajectory);
  CheckReport report;
  report.robot = cm.config.robot;
  report.motion = trajectory.motion.empty() ? cm.spec.name : trajectory.motion;
  report.knots = static_cast<int>(trajectory.size());
  DynamicsResults dyn = check_dynamics(cm, data, trajectory);
  ImpulseResults imp = check_impulses(cm, data, trajectory);
  ContactResults con = check_contacts(cm, data, trajectory);
  ForceResults frc = check_forces(cm, data, trajectory);
  JointResults jnt = check_joints(cm, trajectory);
  // CheckKind order.
  report.results = {
      check_schedule(cm, trajectory), std::move(dyn.integration), std::move(dyn.base),
      std::move(dyn.joints),          std::move(dyn.momentum),    std::move(imp.residual),
      std::move(con.speed),           std::move(con.distance),    std::move(con.drift),
      std::move(con.landing),         std::move(con.swing),       std::move(frc.cone),
      std::move(frc.normal),          std::move(imp.cone),        std::move(imp.normal),
      std::move(frc.liftoff),         std::move(frc.step),        std::move(jnt.position),
      std::move(jnt.velocity),        std::move(jnt.effort),      std::move(jnt.torque_speed)};
  for (std::size_t i = 0; i < report.results.size(); ++i) {
    ensure(static_cast<std::size_t>(report.results[i].kind) == i, "check: results out of order");
  }
  return report;
}

CheckReport check_plan(const model::Robot& robot, const motion::MotionSpec& spec,
                       const motion::Trajectory& trajectory, const CheckBounds& bounds) {
  const CheckModel cm = make_check_model(robot, spec, bounds);
  CheckData data(cm);
  return check_plan(cm, data, trajectory);
}

}  // namespace mato::check
