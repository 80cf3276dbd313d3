#pragma once
// The hardware state estimator: base orientation from the IMU (its initial yaw removed, since
// mato's world has x forward at start), base position and velocity from LegOdometryFilter,
// contacts from ContactEstimator. One update per control cycle; no allocation after
// construction. Output in the form of mato-sim's RobotState base: world-frame position,
// orientation base to world, world-frame linear and angular velocity.
#include <array>

#include "mato/core/types.hpp"
#include "mato/core/yaml.hpp"
#include "mato/estimation/contact_estimator.hpp"
#include "mato/estimation/leg_kinematics.hpp"
#include "mato/estimation/leg_odometry_filter.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::estimation {

struct ImuReading {
  Quat orientation = Quat::Identity();      // base to world (z up); yaw arbitrary
  Vec3 angular_velocity = Vec3::Zero();     // base frame
  Vec3 linear_acceleration = Vec3::Zero();  // base frame, specific force (+9.81 up at rest)
};

struct EstimatorConfig {
  LegOdometryConfig filter;  // foot_radius is taken from the robot
  ContactConfig contact;
  bool zero_initial_yaw = true;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
};
// An `estimator` YAML mapping: {filter: {...}, contact: {...}, zero_initial_yaw, gravity}.
EstimatorConfig parse_estimator_config(const YamlNode& node, const EstimatorConfig& defaults);

struct BaseEstimate {
  bool initialized = false;
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  Vec3 linear_velocity = Vec3::Zero();   // world
  Vec3 angular_velocity = Vec3::Zero();  // world
  std::array<bool, kNumLegs> contact{};
  std::array<double, kNumLegs> contact_trust{};
  std::array<Vec3, kNumLegs> feet{};         // world, the filter's foot states
  std::array<Vec3, kNumLegs> foot_forces{};  // world, ground on foot
};

class StateEstimator {
 public:
  StateEstimator(const model::Robot& robot, EstimatorConfig config);

  // One cycle: measured joints (q, qd; tau is the joint torque the drives apply), the newest
  // IMU reading, and the time since the previous update (ignored on the first). The first
  // update initialises: position (0, 0, h) with h from the feet assumed on the ground.
  const BaseEstimate& update(const JointVector& q, const JointVector& qd, const JointVector& tau,
                             const ImuReading& imu, double dt);
  // The next update initialises again (e.g. after the robot was picked up and put down).
  void reset();

  const BaseEstimate& estimate() const { return estimate_; }
  const LegOdometryFilter& filter() const { return filter_; }

 private:
  EstimatorConfig config_;
  LegKinematics kinematics_;
  ContactEstimator contacts_;
  LegOdometryFilter filter_;
  Quat yaw_correction_ = Quat::Identity();
  BaseEstimate estimate_;
};

}  // namespace mato::estimation
