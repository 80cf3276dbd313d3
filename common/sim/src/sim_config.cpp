#include "mato/sim/sim_config.hpp"

#include <cmath>
#include <string>

#include "mato/core/error.hpp"

namespace mato::sim {

namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

void check_kinds(const PerJointKind& values, const char* field, bool allow_zero) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double x = values[k];
    ensure(std::isfinite(x) && (allow_zero ? x >= 0.0 : x > 0.0),
           "sim config: {}[{}] must be {} 0, got {}", field, k, allow_zero ? ">=" : ">", x);
  }
}

// A number read from `node[key]` if present, checked against a lower bound.
void read_number(const YamlNode& node, const char* key, double& value, double lower, bool strict) {
  const std::optional<YamlNode> child = node.find(key);
  if (!child) return;
  const double x = child->as<double>();
  if (strict ? !(x > lower) : !(x >= lower))
    child->fail_here("must be {} {}, got {}", strict ? ">" : ">=", lower, x);
  value = x;
}

void read_kinds(const YamlNode& node, const char* key, PerJointKind& values, bool allow_zero) {
  const std::optional<YamlNode> child = node.find(key);
  if (!child) return;
  const std::vector<double> list = child->as_doubles(kJointsPerLeg);
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (allow_zero ? !(list[k] >= 0.0) : !(list[k] > 0.0))
      child->at(k).fail_here("must be {} 0 (abad, hip, knee), got {}", allow_zero ? ">=" : ">",
                             list[k]);
    values[k] = list[k];
  }
}

}  // namespace

void validate(const SimConfig& config) {
  ensure(std::isfinite(config.time_step) && config.time_step > 0.0 && config.time_step <= 0.01,
         "sim config: time_step must be in (0, 0.01] s, got {}", config.time_step);
  ensure(finite(config.gravity), "sim config: gravity must be finite");
  ensure(std::isfinite(config.joint_cfm) && config.joint_cfm >= 0.0 && config.joint_cfm <= 1e-3,
         "sim config: joint_cfm must be in [0, 1e-3], got {}", config.joint_cfm);
  const ContactConfig& c = config.contact;
  ensure(std::isfinite(c.friction) && c.friction >= 0.0,
         "sim config: contact.friction must be >= 0, got {}", c.friction);
  ensure(std::isfinite(c.stiffness) && c.stiffness > 0.0,
         "sim config: contact.stiffness must be > 0, got {}", c.stiffness);
  ensure(std::isfinite(c.damping) && c.damping >= 0.0,
         "sim config: contact.damping must be >= 0, got {}", c.damping);
  ensure(c.max_points >= 1 && c.max_points <= 16,
         "sim config: contact.max_points must be in [1, 16], got {}", c.max_points);
  const JointStopConfig& s = config.joint_stops;
  ensure(std::isfinite(s.stiffness) && s.stiffness > 0.0,
         "sim config: joint_stops.stiffness must be > 0, got {}", s.stiffness);
  ensure(std::isfinite(s.damping) && s.damping >= 0.0,
         "sim config: joint_stops.damping must be >= 0, got {}", s.damping);
  const MotorConfig& m = config.motors;
  ensure(std::isfinite(m.low_torque_limit) && m.low_torque_limit >= 0.0,
         "sim config: motors.low_torque_limit must be >= 0, got {}", m.low_torque_limit);
  check_kinds(m.damping_kd, "motors.damping_kd", true);
  check_kinds(m.max_kp, "motors.max_kp", true);
  check_kinds(m.max_kd, "motors.max_kd", true);
  if (m.torque_speed) {
    check_kinds(m.torque_speed->stall_torque, "motors.torque_speed.stall_torque", false);
    check_kinds(m.torque_speed->no_load_velocity, "motors.torque_speed.no_load_velocity", false);
  }
  ensure(std::isfinite(config.terrain.depth) && config.terrain.depth > 0.0,
         "sim config: terrain.depth must be > 0, got {}", config.terrain.depth);
  ensure(std::isfinite(config.terrain.extent) && config.terrain.extent > 0.0,
         "sim config: terrain.extent must be > 0, got {}", config.terrain.extent);
}

SimConfig parse_sim_config(const YamlNode& node, const SimConfig& defaults) {
  SimConfig config = defaults;
  node.expect_only_keys({"time_step", "gravity", "fixed_base", "joint_friction", "armature",
                         "joint_cfm", "contact", "joint_stops", "motors", "terrain"});
  read_number(node, "time_step", config.time_step, 0.0, true);
  if (config.time_step > 0.01)
    node["time_step"].fail_here("must be at most 0.01 s, got {}", config.time_step);
  if (const auto g = node.find("gravity")) {
    const std::vector<double> xyz = g->as_doubles(3);
    config.gravity = Vec3(xyz[0], xyz[1], xyz[2]);
  }
  config.fixed_base = node.get_or("fixed_base", config.fixed_base);
  config.joint_friction = node.get_or("joint_friction", config.joint_friction);
  config.armature = node.get_or("armature", config.armature);
  read_number(node, "joint_cfm", config.joint_cfm, 0.0, false);
  if (const auto contact = node.find("contact")) {
    contact->expect_only_keys({"friction", "stiffness", "damping", "max_points"});
    read_number(*contact, "friction", config.contact.friction, 0.0, false);
    read_number(*contact, "stiffness", config.contact.stiffness, 0.0, true);
    read_number(*contact, "damping", config.contact.damping, 0.0, false);
    if (const auto points = contact->find("max_points")) {
      const int n = points->as<int>();
      if (n < 1 || n > 16) points->fail_here("must be in [1, 16], got {}", n);
      config.contact.max_points = n;
    }
  }
  if (const auto stops = node.find("joint_stops")) {
    stops->expect_only_keys({"stiffness", "damping"});
    read_number(*stops, "stiffness", config.joint_stops.stiffness, 0.0, true);
    read_number(*stops, "damping", config.joint_stops.damping, 0.0, false);
  }
  if (const auto motors = node.find("motors")) {
    motors->expect_only_keys(
        {"low_torque_limit", "damping_kd", "max_kp", "max_kd", "torque_speed"});
    read_number(*motors, "low_torque_limit", config.motors.low_torque_limit, 0.0, false);
    read_kinds(*motors, "damping_kd", config.motors.damping_kd, true);
    read_kinds(*motors, "max_kp", config.motors.max_kp, true);
    read_kinds(*motors, "max_kd", config.motors.max_kd, true);
    if (const auto ts = motors->find("torque_speed")) {
      ts->expect_only_keys({"stall_torque", "no_load_velocity"});
      (void)(*ts)["stall_torque"];  // both are required: operator[] names the missing one
      (void)(*ts)["no_load_velocity"];
      TorqueSpeedConfig line;
      read_kinds(*ts, "stall_torque", line.stall_torque, false);
      read_kinds(*ts, "no_load_velocity", line.no_load_velocity, false);
      config.motors.torque_speed = line;
    }
  }
  if (const auto terrain = node.find("terrain")) {
    terrain->expect_only_keys({"depth", "extent"});
    read_number(*terrain, "depth", config.terrain.depth, 0.0, true);
    read_number(*terrain, "extent", config.terrain.extent, 0.0, true);
  }
  validate(config);
  return config;
}

}  // namespace mato::sim
