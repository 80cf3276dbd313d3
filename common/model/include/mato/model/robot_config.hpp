#pragma once
// The per-robot YAML beside the URDF (deploy/robots/<robot>.yaml): leg order, joint names,
// foot frames, operating limits, armature, gains, standing pose, spine conversions.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/core/yaml.hpp"

namespace mato::model {

// Joint kinds of a leg, in the order of RobotConfig::LegConfig::joints.
enum class LegJoint { Abad = 0, Hip = 1, Knee = 2 };
inline constexpr std::array<const char*, kJointsPerLeg> kLegJointNames = {"abad", "hip", "knee"};

// The motor's torque-speed line seen at the joint (DC motor at the battery voltage): full torque
// `stall_torque` at rest, falling linearly to zero at `no_load_speed`. Optional in the YAML
// (fields `stall_torque` and `no_load_speed` of a joint kind, both or neither) because not every
// robot publishes its motor data.
struct TorqueSpeedLine {
  double stall_torque = 0.0;   // N m, joint side, > 0
  double no_load_speed = 0.0;  // rad/s, joint side, > 0
};

struct JointLimitConfig {
  double lower = 0.0;                           // rad
  double upper = 0.0;                           // rad
  double velocity = 0.0;                        // rad/s
  double effort = 0.0;                          // N m
  std::optional<TorqueSpeedLine> torque_speed;  // absent: only `effort` bounds the torque

  // The largest |tau| available at joint speed `speed` (rad/s, either sign):
  // min(effort, stall_torque (1 - |speed| / no_load_speed)), never below 0; `effort` when the
  // robot has no torque-speed line.
  double max_torque(double speed) const;
};

struct LegConfig {
  std::string name;                               // FR, FL, HR, HL
  std::array<std::string, kJointsPerLeg> joints;  // URDF joint names: abad, hip, knee
  std::string foot_frame;                         // URDF link or frame at the foot point
};

// Spine-board conversions (Mini Cheetah only), per leg index 0..3.
struct SpineConfig {
  std::array<double, kNumLegs> abad_sign{}, abad_offset{};
  std::array<double, kNumLegs> hip_sign{}, hip_offset{};
  std::array<double, kNumLegs> knee_sign{}, knee_offset{};
};

// Sensor error levels from the datasheets (optional `sensors:` section; the robot YAML cites the
// sources). The simulator's perturbed flights corrupt what they publish with these
// (mato::sim::SensorNoise): white noise of the given density at the publishing rate, plus a
// bias drawn once per flight with the given standard deviation. SI units.
struct ImuSensorConfig {
  double gyro_noise_density = 0.0;   // rad/s/sqrt(Hz)
  double gyro_bias = 0.0;            // rad/s, 1 sigma
  double accel_noise_density = 0.0;  // m/s^2/sqrt(Hz)
  double accel_bias = 0.0;           // m/s^2, 1 sigma
  double attitude_error = 0.0;       // rad, roll and pitch of the orientation output, 1 sigma
  double heading_error = 0.0;        // rad, yaw of the orientation output, 1 sigma
};
struct EncoderSensorConfig {
  std::array<double, kJointsPerLeg> resolution{};  // rad at the joint, one count (quantisation)
  std::array<double, kJointsPerLeg> bias{};        // rad at the joint, 1 sigma (offset per flight)
  std::array<double, kJointsPerLeg> velocity_noise{};  // rad/s at the joint, 1 sigma per sample
};
struct SensorConfig {
  ImuSensorConfig imu;
  EncoderSensorConfig encoders;
};

struct RobotConfig {
  std::string robot;
  std::string yaml_path;  // the file this was read from ("" if from a string)
  std::string urdf_path;  // resolved against the YAML's directory
  std::string base_link;
  std::array<LegConfig, kNumLegs> legs;  // THIS order is the joint order in q and v
  double foot_radius = 0.0;
  std::array<JointLimitConfig, kJointsPerLeg> joint_limits;  // per kind: abad, hip, knee
  std::array<double, kJointsPerLeg> armature{};
  std::array<double, kJointsPerLeg> kp{};
  std::array<double, kJointsPerLeg> kd{};
  double standing_base_height = 0.0;
  std::array<double, kNumJoints> standing_joints{};  // leg order
  std::optional<SpineConfig> spine;
  std::optional<SensorConfig> sensors;  // absent: no published sensor data

  // URDF joint names in q/v order (legs in order, abad/hip/knee within each).
  std::vector<std::string> joint_order() const;
};

// Parses the schema of /deploy/robots/*.yaml (unknown keys are errors). `yaml_dir` is the
// directory the `urdf:` entry is relative to.
RobotConfig parse_robot_config(const YamlNode& root, const std::string& yaml_dir);
RobotConfig load_robot_config(const std::string& yaml_path);

}  // namespace mato::model
