#pragma once
// A trajectory prepared for tracking. The constructor checks it against the robot (name,
// joint names, finite values, at least two knots) and precomputes what the controllers need
// that a Trajectory does not carry: Euler angles unwrapped along the plan (so a 180 deg twist
// is a yaw going from 0 to pi, not a jump to -pi), joint accelerations, and each leg's stance
// intervals. Built outside the control loop (it allocates); sampling does not allocate.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mato/control/state_bounds.hpp"
#include "mato/control/types.hpp"
#include "mato/model/robot_config.hpp"
#include "mato/motion/contact_schedule.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::control {

// The plan at one instant.
struct ReferencePoint {
  motion::TrajectoryKnot knot;  // interpolated as motion::interpolate does
  Vec3 rpy = Vec3::Zero();      // base (roll, pitch, yaw), unwrapped, linear between knots
  // Joint accelerations: the slope of the knots' joint velocities on the segment (the
  // derivative of the linearly interpolated qd_j); for a plan of secant rates, those of the
  // joints' cubic (Plan::sample). Zero beyond the ends.
  JointVector joint_acceleration = JointVector::Zero();
  double plan_time = 0.0;  // where on the plan this was sampled (clamped to its span)
};

// A leg's flight between two stance intervals.
struct Swing {
  double liftoff = 0.0;    // -inf when the plan starts with the leg in the air
  double touchdown = 0.0;  // +inf when the leg never lands again
};

// A plan longer than this is a sender's error (an hour; the shipped motions last seconds).
inline constexpr double kMaxPlanDuration = 3600.0;  // s

class Plan {
 public:
  // `joint_names`: the names the plan was sent with (empty when the sender did not know them).
  // Every knot must be a state the robot can be in (`bounds`: state_bounds.hpp) and the plan
  // no longer than kMaxPlanDuration. Throws mato::Error naming what is wrong.
  Plan(motion::Trajectory trajectory, const model::RobotConfig& robot,
       std::span<const std::string> joint_names = {}, std::uint64_t id = 0,
       const StateBounds& bounds = {});

  std::uint64_t id() const { return id_; }
  const motion::Trajectory& trajectory() const { return trajectory_; }
  const std::string& motion() const { return trajectory_.motion; }
  double start_time() const { return trajectory_.knots.front().time; }
  double end_time() const { return trajectory_.knots.back().time; }
  double duration() const { return end_time() - start_time(); }

  // The plan at time t (clamped to [start, end]); after the end, its last pose at rest (base,
  // joint rates and centroidal momentum zero).
  void sample(double t, ReferencePoint& out) const;

  // Stance flags as the knots hold them (the flag of the knot at or before t).
  bool in_stance(int leg, double t) const;
  bool all_in_stance(double t) const;
  // Stance intervals [start, end) of a leg, in plan time (the last one may end at end_time()).
  const std::vector<motion::Interval>& stance(int leg) const {
    return stance_[static_cast<std::size_t>(leg)];
  }
  // The flight the leg is in at time t, or nullopt when it is in stance.
  std::optional<Swing> swing_at(int leg, double t) const;

 private:
  std::uint64_t id_;
  motion::Trajectory trajectory_;
  std::vector<Vec3> rpy_;                // per knot
  std::vector<JointVector> joint_rate_;  // per knot: the cubic's joint rates
  bool secant_rates_ = false;            // every knot's joint rates: the secant into it
  std::array<std::vector<motion::Interval>, kNumLegs> stance_;
};

// Throws mato::Error unless the trajectory was made for this robot: the same robot name, and
// (when given) the same joint names in the same order.
void check_plan_robot(const motion::Trajectory& trajectory, const model::RobotConfig& robot,
                      std::span<const std::string> joint_names);

}  // namespace mato::control
