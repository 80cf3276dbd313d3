#include "mato/model/robot_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace mato::model {

namespace {

template <std::size_t N> std::array<double, N> fixed_doubles(const YamlNode& node) {
  const std::vector<double> values = node.as_doubles(N);
  std::array<double, N> out{};
  std::copy(values.begin(), values.end(), out.begin());
  return out;
}

template <std::size_t N> std::array<double, N> non_negative(const YamlNode& node) {
  const auto values = fixed_doubles<N>(node);
  for (std::size_t i = 0; i < N; ++i) {
    if (values[i] < 0.0) node.at(i).fail_here("must be >= 0, got {}", values[i]);
  }
  return values;
}

LegConfig parse_leg(const YamlNode& node) {
  node.expect_only_keys({"name", "joints", "foot_frame"});
  LegConfig leg;
  leg.name = node.get<std::string>("name");
  const YamlNode joints = node["joints"];
  if (joints.size() != kJointsPerLeg) {
    joints.fail_here("expected {} joint names (abad, hip, knee), got {}", kJointsPerLeg,
                     joints.size());
  }
  for (std::size_t j = 0; j < kJointsPerLeg; ++j) leg.joints[j] = joints.at(j).as<std::string>();
  leg.foot_frame = node.get<std::string>("foot_frame");
  return leg;
}

double positive_field(const YamlNode& node, const std::string& key) {
  const double value = node.get<double>(key);  // as<double> already refuses inf / nan
  if (!(value > 0.0)) node[key].fail_here("must be positive, got {}", value);
  return value;
}

JointLimitConfig parse_limit(const YamlNode& node) {
  node.expect_only_keys({"lower", "upper", "velocity", "effort", "stall_torque", "no_load_speed"});
  JointLimitConfig limit;
  limit.lower = node.get<double>("lower");
  limit.upper = node.get<double>("upper");
  limit.velocity = node.get<double>("velocity");
  limit.effort = node.get<double>("effort");
  if (!(limit.lower < limit.upper)) {
    node.fail_here("lower ({}) must be below upper ({})", limit.lower, limit.upper);
  }
  if (!(limit.velocity > 0.0))
    node["velocity"].fail_here("must be positive, got {}", limit.velocity);
  if (!(limit.effort > 0.0)) node["effort"].fail_here("must be positive, got {}", limit.effort);
  // A line needs both ends: half of it would silently mean "no line".
  const bool has_stall = node.has("stall_torque"), has_no_load = node.has("no_load_speed");
  if (has_stall != has_no_load) {
    node.fail_here("stall_torque and no_load_speed go together: '{}' is missing",
                   has_stall ? "no_load_speed" : "stall_torque");
  }
  if (has_stall) {
    limit.torque_speed = TorqueSpeedLine{positive_field(node, "stall_torque"),
                                         positive_field(node, "no_load_speed")};
  }
  return limit;
}

}  // namespace

double JointLimitConfig::max_torque(double speed) const {
  if (!torque_speed) return effort;
  const double line =
      torque_speed->stall_torque * (1.0 - std::abs(speed) / torque_speed->no_load_speed);
  return std::clamp(line, 0.0, effort);
}

std::vector<std::string> RobotConfig::joint_order() const {
  std::vector<std::string> order;
  for (const LegConfig& leg : legs) order.insert(order.end(), leg.joints.begin(), leg.joints.end());
  return order;
}

namespace {

double non_negative_number(const YamlNode& node, const char* key) {
  const double x = node.get<double>(key);
  if (!(x >= 0.0)) node[key].fail_here("must be >= 0, got {}", x);
  return x;
}

SensorConfig parse_sensors(const YamlNode& node) {
  node.expect_only_keys({"imu", "encoders"});
  SensorConfig sensors;
  const YamlNode imu = node["imu"];
  imu.expect_only_keys({"gyro_noise_density", "gyro_bias", "accel_noise_density", "accel_bias",
                        "attitude_error", "heading_error"});
  sensors.imu.gyro_noise_density = non_negative_number(imu, "gyro_noise_density");
  sensors.imu.gyro_bias = non_negative_number(imu, "gyro_bias");
  sensors.imu.accel_noise_density = non_negative_number(imu, "accel_noise_density");
  sensors.imu.accel_bias = non_negative_number(imu, "accel_bias");
  sensors.imu.attitude_error = non_negative_number(imu, "attitude_error");
  sensors.imu.heading_error = non_negative_number(imu, "heading_error");
  const YamlNode encoders = node["encoders"];
  encoders.expect_only_keys({"resolution", "bias", "velocity_noise"});
  sensors.encoders.resolution = non_negative<kJointsPerLeg>(encoders["resolution"]);
  sensors.encoders.bias = non_negative<kJointsPerLeg>(encoders["bias"]);
  sensors.encoders.velocity_noise = non_negative<kJointsPerLeg>(encoders["velocity_noise"]);
  return sensors;
}

}  // namespace

RobotConfig parse_robot_config(const YamlNode& root, const std::string& yaml_dir) {
  root.expect_only_keys({"robot", "urdf", "base_link", "legs", "foot_radius", "joint_limits",
                         "armature", "pd_gains", "standing_pose", "spine", "sensors"});
  RobotConfig config;
  config.robot = root.get<std::string>("robot");
  const std::filesystem::path urdf = root.get<std::string>("urdf");
  config.urdf_path = (urdf.is_absolute() ? urdf : std::filesystem::path(yaml_dir) / urdf)
                         .lexically_normal()
                         .string();
  config.base_link = root.get<std::string>("base_link");

  const YamlNode legs = root["legs"];
  if (legs.size() != kNumLegs) legs.fail_here("expected {} legs, got {}", kNumLegs, legs.size());
  std::set<std::string> leg_names, joint_names;
  for (std::size_t l = 0; l < kNumLegs; ++l) {
    config.legs[l] = parse_leg(legs.at(l));
    if (!leg_names.insert(config.legs[l].name).second) {
      legs.at(l)["name"].fail_here("duplicate leg name '{}'", config.legs[l].name);
    }
    for (std::size_t j = 0; j < kJointsPerLeg; ++j) {
      if (!joint_names.insert(config.legs[l].joints[j]).second) {
        legs.at(l)["joints"].at(j).fail_here("joint '{}' is listed twice",
                                             config.legs[l].joints[j]);
      }
    }
  }

  config.foot_radius = root.get<double>("foot_radius");
  if (!(config.foot_radius > 0.0)) root["foot_radius"].fail_here("must be positive");

  const YamlNode limits = root["joint_limits"];
  limits.expect_only_keys({"abad", "hip", "knee"});
  for (std::size_t j = 0; j < kJointsPerLeg; ++j) {
    config.joint_limits[j] = parse_limit(limits[kLegJointNames[j]]);
  }
  config.armature = non_negative<kJointsPerLeg>(root["armature"]);

  const YamlNode gains = root["pd_gains"];
  gains.expect_only_keys({"kp", "kd"});
  config.kp = non_negative<kJointsPerLeg>(gains["kp"]);
  config.kd = non_negative<kJointsPerLeg>(gains["kd"]);

  const YamlNode standing = root["standing_pose"];
  standing.expect_only_keys({"base_height", "joints"});
  config.standing_base_height = standing.get<double>("base_height");
  if (!(config.standing_base_height > 0.0)) standing["base_height"].fail_here("must be positive");
  const YamlNode standing_joints = standing["joints"];
  config.standing_joints = fixed_doubles<kNumJoints>(standing_joints);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointLimitConfig& limit = config.joint_limits[i % kJointsPerLeg];
    const double value = config.standing_joints[i];
    if (value < limit.lower || value > limit.upper) {
      standing_joints.at(i).fail_here("{} ({}) lies outside joint_limits.{} [{}, {}]", value,
                                      config.legs[i / kJointsPerLeg].joints[i % kJointsPerLeg],
                                      kLegJointNames[i % kJointsPerLeg], limit.lower, limit.upper);
    }
  }

  if (const auto spine = root.find("spine")) {
    spine->expect_only_keys(
        {"abad_sign", "abad_offset", "hip_sign", "hip_offset", "knee_sign", "knee_offset"});
    SpineConfig s;
    s.abad_sign = fixed_doubles<kNumLegs>((*spine)["abad_sign"]);
    s.abad_offset = fixed_doubles<kNumLegs>((*spine)["abad_offset"]);
    s.hip_sign = fixed_doubles<kNumLegs>((*spine)["hip_sign"]);
    s.hip_offset = fixed_doubles<kNumLegs>((*spine)["hip_offset"]);
    s.knee_sign = fixed_doubles<kNumLegs>((*spine)["knee_sign"]);
    s.knee_offset = fixed_doubles<kNumLegs>((*spine)["knee_offset"]);
    for (std::size_t l = 0; l < kNumLegs; ++l) {
      if (s.knee_sign[l] == 0.0) (*spine)["knee_sign"].at(l).fail_here("must not be zero");
    }
    config.spine = s;
  }
  if (const auto sensors = root.find("sensors")) config.sensors = parse_sensors(*sensors);
  return config;
}

RobotConfig load_robot_config(const std::string& yaml_path) {
  const YamlNode root = YamlNode::load_file(yaml_path);
  const std::filesystem::path path(yaml_path);
  RobotConfig config = parse_robot_config(root, path.parent_path().string());
  config.yaml_path = yaml_path;
  if (config.robot != path.stem().string()) {
    root["robot"].fail_here("robot name '{}' must equal the file name '{}'", config.robot,
                            path.stem().string());
  }
  return config;
}

}  // namespace mato::model
