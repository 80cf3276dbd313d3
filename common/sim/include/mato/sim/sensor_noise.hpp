#pragma once
// What the sensors of a perturbed flight report: the true state corrupted at the robot YAML's
// datasheet levels (model::SensorConfig) times a factor.
//   IMU      angular rate and specific force: + bias (drawn once, N(0, bias) per axis) + white
//            noise N(0, density sqrt(1 / sample_period)) per sample; orientation: x a fixed
//            error rotation (roll and pitch N(0, attitude_error), yaw N(0, heading_error))
//   encoders joint angle: + offset (drawn once, N(0, bias)), then quantised to the resolution;
//            joint rate: + N(0, velocity_noise) per sample
// The base pose and twist (ground truth, RobotState.base_source) and everything else pass
// unchanged. Seeded: the same seed gives the same noise sequence.
#include <cstdint>
#include <random>

#include "mato/model/robot_config.hpp"
#include "mato/sim/sim_state.hpp"

namespace mato::sim {

class SensorNoise {
 public:
  SensorNoise() = default;  // disabled: measure() returns the truth
  // Throws mato::Error if scale > 0 and the robot has no `sensors`, or if sample_period <= 0.
  SensorNoise(const model::RobotConfig& robot, double scale, double sample_period,
              std::uint64_t seed);

  bool enabled() const { return enabled_; }
  // The reported state (a copy kept inside; valid until the next call).
  const SimState& measure(const SimState& truth);

  const Vec3& gyro_bias() const { return gyro_bias_; }
  const Vec3& accel_bias() const { return accel_bias_; }
  const VecX& encoder_offset() const { return encoder_offset_; }

 private:
  double gaussian();

  bool enabled_ = false;
  model::SensorConfig config_{};
  double scale_ = 0.0;
  double sample_period_ = 0.0;
  std::mt19937_64 engine_;
  Vec3 gyro_bias_ = Vec3::Zero(), accel_bias_ = Vec3::Zero();
  Quat attitude_error_ = Quat::Identity();
  VecX encoder_offset_;
  SimState measured_;
};

}  // namespace mato::sim
