#include "mato/control/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <spdlog/fmt/fmt.h>

#include "mato/control/orientation.hpp"
#include "mato/core/error.hpp"

namespace mato::control {

void check_plan_robot(const motion::Trajectory& trajectory, const model::RobotConfig& robot,
                      std::span<const std::string> joint_names) {
  ensure(trajectory.robot == robot.robot,
         "plan '{}' was made for robot '{}', this controller drives '{}'", trajectory.motion,
         trajectory.robot, robot.robot);
  if (joint_names.empty()) return;
  const std::vector<std::string> expected = robot.joint_order();
  ensure(joint_names.size() == expected.size(), "plan '{}' names {} joints, robot '{}' has {}",
         trajectory.motion, joint_names.size(), robot.robot, expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ensure(joint_names[i] == expected[i], "plan '{}': joint_names[{}] is '{}', expected '{}'",
           trajectory.motion, i, joint_names[i], expected[i]);
  }
}

Plan::Plan(motion::Trajectory trajectory, const model::RobotConfig& robot,
           std::span<const std::string> joint_names, std::uint64_t id, const StateBounds& bounds)
    : id_(id), trajectory_(std::move(trajectory)) {
  check_plan_robot(trajectory_, robot, joint_names);
  ensure(trajectory_.knots.size() >= 2, "plan '{}' has {} knot(s); tracking needs at least 2",
         trajectory_.motion, trajectory_.knots.size());
  motion::check_trajectory(trajectory_, 1e-6);
  const double span = trajectory_.knots.back().time - trajectory_.knots.front().time;
  ensure(span <= kMaxPlanDuration, "plan '{}' lasts {:.6g} s, longer than {:.6g} s",
         trajectory_.motion, span, kMaxPlanDuration);
  for (std::size_t i = 0; i < trajectory_.knots.size(); ++i) {
    const motion::TrajectoryKnot& k = trajectory_.knots[i];
    if (auto problem =
            check_state_bounds(k.q, k.v, robot, bounds, fmt::format("Trajectory.knots[{}]", i)))
      fail("plan '{}': {}", trajectory_.motion, *problem);
  }

  const auto& knots = trajectory_.knots;
  rpy_.reserve(knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const Vec3 rpy = rpy_from_quaternion(knots[i].orientation());
    rpy_.push_back(i == 0 ? rpy : unwrap_rpy_near(rpy, rpy_.back()));
  }
  // Semi-implicit Euler throughout: every knot's joint rates are the secant into it.
  secant_rates_ = true;
  for (std::size_t i = 1; i < knots.size() && secant_rates_; ++i) {
    const JointVector secant = (knots[i].q.tail<kNumJoints>() - knots[i - 1].q.tail<kNumJoints>()) /
                               (knots[i].time - knots[i - 1].time);
    const JointVector rate = knots[i].v.tail<kNumJoints>();
    secant_rates_ = ((secant - rate).array().abs() <= 1e-9 * (1.0 + rate.array().abs())).all();
  }
  // Joint rates at the knots for the cubic (Plan::sample): the time-weighted mean of the
  // neighbouring secants, the end knots' own rates.
  joint_rate_.reserve(knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (i == 0 || i + 1 == knots.size()) {
      joint_rate_.push_back(knots[i].v.tail<kNumJoints>());
      continue;
    }
    const double h0 = knots[i].time - knots[i - 1].time;
    const double h1 = knots[i + 1].time - knots[i].time;
    const JointVector s0 = (knots[i].q.tail<kNumJoints>() - knots[i - 1].q.tail<kNumJoints>()) / h0;
    const JointVector s1 = (knots[i + 1].q.tail<kNumJoints>() - knots[i].q.tail<kNumJoints>()) / h1;
    joint_rate_.push_back((h1 * s0 + h0 * s1) / (h0 + h1));
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    auto& intervals = stance_[static_cast<std::size_t>(leg)];
    const auto flag = [leg](const motion::TrajectoryKnot& k) {
      return k.contacts[static_cast<std::size_t>(leg)];
    };
    for (std::size_t i = 0; i < knots.size(); ++i) {
      if (!flag(knots[i]) || (i > 0 && flag(knots[i - 1]))) continue;
      std::size_t j = i;
      while (j < knots.size() && flag(knots[j])) ++j;
      intervals.push_back({knots[i].time, j < knots.size() ? knots[j].time : knots.back().time});
    }
  }
}

void Plan::sample(double t, ReferencePoint& out) const {
  const auto& knots = trajectory_.knots;
  const double tc = std::clamp(t, start_time(), end_time());
  out.plan_time = tc;
  out.knot = motion::interpolate(trajectory_, tc);
  const std::size_t i = motion::segment_index(trajectory_, tc);
  const double alpha = (tc - knots[i].time) / (knots[i + 1].time - knots[i].time);
  out.rpy = (1.0 - alpha) * rpy_[i] + alpha * rpy_[i + 1];
  // At the knots the interpolated orientation is the knot's own; between them, slerp and the
  // linear rpy differ at second order, so the rpy stay the plan's (continuous) angles.
  // Joints. A plan whose rates are semi-implicit Euler's throughout (each knot's the secant
  // into it, as mato-wbd's are when no impact resets them: the zero-g turns) lags its rates by
  // half a step behind its positions; tracking both bent the A1's strokes and turned it 99 deg
  // instead of 90, and in the air nothing but the joints' path turns the trunk. Its joints
  // follow the C1 cubic through the knots' positions with joint_rate_ at the knots, whose rates
  // and accelerations are those of its positions. Other plans keep the knots' rates, linear
  // between knots, with their slope as acceleration (docs/control.md says why).
  const double h = knots[i + 1].time - knots[i].time;
  const bool inside = t >= start_time() && t < end_time();
  const double s = alpha, s2 = alpha * alpha, s3 = s2 * alpha;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int j = kJointsPerLeg * leg;
    const auto q0 = knots[i].q.segment<kJointsPerLeg>(7 + j);
    const auto q1 = knots[i + 1].q.segment<kJointsPerLeg>(7 + j);
    const auto v0 = knots[i].v.segment<kJointsPerLeg>(6 + j);
    const auto v1 = knots[i + 1].v.segment<kJointsPerLeg>(6 + j);
    auto acceleration = out.joint_acceleration.segment<kJointsPerLeg>(j);
    if (!secant_rates_) {
      acceleration = inside ? Vec3((v1 - v0) / h) : Vec3::Zero();
      continue;
    }
    const Vec3 m0 = h * joint_rate_[i].segment<kJointsPerLeg>(j);
    const Vec3 m1 = h * joint_rate_[i + 1].segment<kJointsPerLeg>(j);
    out.knot.q.segment<kJointsPerLeg>(7 + j) = (2 * s3 - 3 * s2 + 1) * q0 + (s3 - 2 * s2 + s) * m0 +
                                               (3 * s2 - 2 * s3) * q1 + (s3 - s2) * m1;
    out.knot.v.segment<kJointsPerLeg>(6 + j) = ((6 * s2 - 6 * s) * q0 + (3 * s2 - 4 * s + 1) * m0 +
                                                (6 * s - 6 * s2) * q1 + (3 * s2 - 2 * s) * m1) /
                                               h;
    acceleration =
        inside
            ? Vec3(((12 * s - 6) * q0 + (6 * s - 4) * m0 + (6 - 12 * s) * q1 + (6 * s - 2) * m1) /
                   (h * h))
            : Vec3::Zero();
  }
  // Beyond its end a plan is held: its last pose at rest. The last knot's rates and momentum
  // are not (a whole-body plan may end with joints still moving and, e.g., L_z = 0.29 kg m^2/s
  // on a standing trot), and tracking them from a standing robot turned it in place.
  if (t > end_time()) {
    out.knot.v.setZero();
    out.knot.h.setZero();
  }
}

bool Plan::in_stance(int leg, double t) const {
  for (const motion::Interval& s : stance(leg)) {
    if (t >= s.start && (t < s.end || (s.end == end_time() && t >= end_time()))) return true;
  }
  return false;
}

bool Plan::all_in_stance(double t) const {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!in_stance(leg, t)) return false;
  }
  return true;
}

std::optional<Swing> Plan::swing_at(int leg, double t) const {
  if (in_stance(leg, t)) return std::nullopt;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Swing swing{-kInf, kInf};
  for (const motion::Interval& s : stance(leg)) {
    if (s.end <= t) swing.liftoff = s.end;
    if (s.start > t) {
      swing.touchdown = s.start;
      break;
    }
  }
  return swing;
}

}  // namespace mato::control
