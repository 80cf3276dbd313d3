#pragma once
// What the simulator reports after every step: ground truth in mato's conventions.
#include <array>
#include <cstdint>

#include "mato/core/types.hpp"
#include "mato/sim/motor.hpp"

namespace mato::sim {

// What an IMU fixed to the base frame origin, axes aligned with the base, would read.
struct ImuReading {
  Quat orientation = Quat::Identity();   // base to world
  Vec3 angular_velocity = Vec3::Zero();  // base frame, rad/s
  // Specific force, base frame, m/s^2: R^T (a - g), a the base origin's acceleration over the
  // last step; +9.81 up when at rest in gravity.
  Vec3 linear_acceleration = Vec3::Zero();
};

struct SimState {
  double time = 0.0;       // s, steps * time_step since the last reset
  std::uint64_t step = 0;  // steps since the last reset
  // q = [p, quaternion x y z w, joints], v = [dp/dt (world), omega (world), joint rates].
  VecX q;
  VecX v;
  VecX tau;  // N m, joint torques the drives applied during the last step
  MotorMode motor_mode = MotorMode::Off;  // of the last step
  std::array<bool, kNumLegs> foot_contact{};
  Eigen::Matrix<double, 3, kNumLegs> foot_force =
      Eigen::Matrix<double, 3, kNumLegs>::Zero();  // N, world, on the robot
  bool body_contact = false;  // a collision shape other than a foot touches the terrain
  ImuReading imu;
};

}  // namespace mato::sim
