#include "mato/sim/sensor_noise.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::sim {

SensorNoise::SensorNoise(const model::RobotConfig& robot, double scale, double sample_period,
                         std::uint64_t seed)
    : scale_(scale), sample_period_(sample_period), engine_(seed) {
  ensure(std::isfinite(scale) && scale >= 0.0, "sensor noise: scale must be >= 0, got {}", scale);
  ensure(std::isfinite(sample_period) && sample_period > 0.0,
         "sensor noise: sample period must be > 0 s, got {}", sample_period);
  encoder_offset_ = VecX::Zero(kNumJoints);
  if (scale == 0.0) return;
  ensure(
      robot.sensors.has_value(),
      "sensor noise: robot '{}' has no `sensors` section in its YAML (no datasheet levels to scale)",
      robot.robot);
  config_ = *robot.sensors;
  enabled_ = true;
  const model::ImuSensorConfig& imu = config_.imu;
  for (int a = 0; a < 3; ++a) gyro_bias_[a] = scale_ * imu.gyro_bias * gaussian();
  for (int a = 0; a < 3; ++a) accel_bias_[a] = scale_ * imu.accel_bias * gaussian();
  const double roll = scale_ * imu.attitude_error * gaussian();
  const double pitch = scale_ * imu.attitude_error * gaussian();
  const double yaw = scale_ * imu.heading_error * gaussian();
  attitude_error_ =
      Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
           Eigen::AngleAxisd(roll, Vec3::UnitX()));
  for (int j = 0; j < kNumJoints; ++j)
    encoder_offset_[j] =
        scale_ * config_.encoders.bias[static_cast<std::size_t>(j % kJointsPerLeg)] * gaussian();
}

double SensorNoise::gaussian() {
  // Box-Muller on this file's own uniforms (std's normal_distribution is implementation-defined).
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

const SimState& SensorNoise::measure(const SimState& truth) {
  measured_ = truth;
  if (!enabled_) return measured_;
  const model::ImuSensorConfig& imu = config_.imu;
  const double rate_root = std::sqrt(1.0 / sample_period_);
  ImuReading& out = measured_.imu;
  out.orientation = (truth.imu.orientation * attitude_error_).normalized();
  for (int a = 0; a < 3; ++a) {
    out.angular_velocity[a] +=
        gyro_bias_[a] + scale_ * imu.gyro_noise_density * rate_root * gaussian();
    out.linear_acceleration[a] +=
        accel_bias_[a] + scale_ * imu.accel_noise_density * rate_root * gaussian();
  }
  const int first_q = static_cast<int>(truth.q.size()) - kNumJoints;
  const int first_v = static_cast<int>(truth.v.size()) - kNumJoints;
  for (int j = 0; j < kNumJoints; ++j) {
    const auto kind = static_cast<std::size_t>(j % kJointsPerLeg);
    double q = truth.q[first_q + j] + encoder_offset_[j];
    const double step = config_.encoders.resolution[kind];
    if (step > 0.0) q = step * std::round(q / step);
    measured_.q[first_q + j] = q;
    measured_.v[first_v + j] += scale_ * config_.encoders.velocity_noise[kind] * gaussian();
  }
  return measured_;
}

}  // namespace mato::sim
