#include "service_config.hpp"

#include <cmath>

#include <filesystem>

#include "mato/core/error.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::mpc_service {

ServiceConfig default_service_config(const std::string& robot_yaml) {
  ServiceConfig c;
  c.robot_yaml = robot_yaml;
  if (!robot_yaml.empty())
    c.control = control::default_control_config(model::load_robot_config(robot_yaml));
  return c;
}

const char* to_string(ContactSource source) {
  switch (source) {
    case ContactSource::None: return "none";
    case ContactSource::GroundTruth: return "ground_truth";
    case ContactSource::Estimated: return "estimated";
  }
  return "unknown";
}

ServiceConfig load_service_config(const std::string& path, const std::string& robot_override) {
  const YamlNode root = YamlNode::load_file(path);
  root.expect_only_keys({"robot", "control", "loop", "status_rate_hz", "gravity", "contact_sensing",
                         "contact_estimator", "base_state", "estimator", "dds", "start_checks",
                         "executed_plans_file", "state_bounds", "estop_writers"});
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::string robot = robot_override;
  if (robot.empty()) {
    const YamlNode node = root["robot"];
    std::filesystem::path p = node.as<std::string>();
    robot = (p.is_relative() ? dir / p : p).string();
  }
  ServiceConfig c = default_service_config(robot);
  const model::RobotConfig robot_config = model::load_robot_config(robot);
  if (auto node = root.find("control"))
    c.control = control::parse_control_config(*node, robot_config);
  if (auto loop = root.find("loop")) {
    loop->expect_only_keys({"rate_hz", "clock", "fifo_priority", "cpu", "lock_memory"});
    if (auto clock = loop->find("clock")) {
      try {
        c.clock = parse_loop_clock(clock->as<std::string>());
      } catch (const Error& e) {
        clock->fail_here("{}", e.what());
      }
    }
    c.rate_hz = loop->get_or("rate_hz", c.rate_hz);
    if (!(c.rate_hz > 0 && c.rate_hz <= 10000))
      (*loop)["rate_hz"].fail_here("must be in (0, 10000] Hz");
    c.realtime.fifo_priority = loop->get_or("fifo_priority", c.realtime.fifo_priority);
    if (c.realtime.fifo_priority < 0 || c.realtime.fifo_priority > 99)
      (*loop)["fifo_priority"].fail_here("must be in 0..99 (0: no SCHED_FIFO)");
    c.realtime.cpu = loop->get_or("cpu", c.realtime.cpu);
    c.realtime.lock_memory = loop->get_or("lock_memory", c.realtime.lock_memory);
  }
  if (auto bounds = root.find("state_bounds")) {
    bounds->expect_only_keys({"joint_position_margin", "joint_velocity_factor", "max_base_speed",
                              "max_base_rate", "max_base_distance"});
    control::StateBounds& b = c.state_bounds;
    const auto positive = [&](const char* key, double& value) {
      value = bounds->get_or(key, value);
      if (!(std::isfinite(value) && value > 0.0))
        (*bounds)[key].fail_here("must be finite and > 0");
    };
    positive("joint_position_margin", b.joint_position_margin);
    positive("joint_velocity_factor", b.joint_velocity_factor);
    positive("max_base_speed", b.max_base_speed);
    positive("max_base_rate", b.max_base_rate);
    positive("max_base_distance", b.max_base_distance);
  }
  if (auto rate = root.find("status_rate_hz")) {
    c.status_rate_hz = rate->as<double>();
    if (!(c.status_rate_hz > 0 && c.status_rate_hz <= 100))
      rate->fail_here("must be in (0, 100] Hz");
  }
  if (auto g = root.find("gravity")) {
    const std::vector<double> v = g->as_doubles(3);
    c.gravity = Vec3(v[0], v[1], v[2]);
  }
  if (auto n = root.find("contact_sensing")) {
    // true / false (the simulator's flags or none), or none | ground_truth | estimated.
    const std::string text = n->as<std::string>();
    if (text == "true" || text == "ground_truth") {
      c.contact_source = ContactSource::GroundTruth;
    } else if (text == "false" || text == "none") {
      c.contact_source = ContactSource::None;
    } else if (text == "estimated") {
      c.contact_source = ContactSource::Estimated;
    } else {
      fail("contact_sensing '{}': expected none, ground_truth, estimated (or true / false)", text);
    }
  }
  if (auto n = root.find("contact_estimator"))
    c.contact_estimator = estimation::parse_contact_config(*n, c.contact_estimator);
  if (auto n = root.find("base_state")) {
    const std::string text = n->as<std::string>();
    if (text != "ground_truth" && text != "estimated")
      n->fail_here("expected ground_truth or estimated, got '{}'", text);
    c.estimate_base = text == "estimated";
  }
  if (auto n = root.find("estimator"))
    c.estimator = estimation::parse_estimator_config(*n, c.estimator);
  if (auto n = root.find("start_checks")) {
    n->expect_only_keys({"health", "status_timeout"});
    if (auto h = n->find("health")) {
      const std::string text = h->as<std::string>();
      if (text == "gateway") c.health = HealthSource::Gateway;
      else if (text == "sim") c.health = HealthSource::Sim;
      else if (text == "none") c.health = HealthSource::None;
      else h->fail_here("expected gateway, sim or none, got '{}'", text);
      c.health_timeout = c.health == HealthSource::Sim ? 3.0 : 0.5;
    }
    if (auto t = n->find("status_timeout")) {
      c.health_timeout = t->as<double>();
      if (!(c.health_timeout > 0.0 && c.health_timeout <= 60.0))
        t->fail_here("must be within (0, 60] s");
    }
  }
  if (auto n = root.find("executed_plans_file")) {
    const std::filesystem::path p = n->as<std::string>();
    if (p.empty()) n->fail_here("must name a file");
    c.executed_plans_file = (p.is_relative() ? dir / p : p).lexically_normal().string();
  }
  if (auto n = root.find("estop_writers")) {
    if (!n->is_sequence()) n->fail_here("must be a list of process names ([mato])");
    c.estop_writers.clear();
    for (const YamlNode& e : n->elements()) {
      c.estop_writers.push_back(e.as<std::string>());
      if (c.estop_writers.back().empty()) e.fail_here("must name a process");
    }
  }
  if (auto dds = root.find("dds")) c.dds = dds::DomainConfig::from_yaml(*dds, dir);
  validate(c);
  return c;
}

const char* to_string(HealthSource source) {
  switch (source) {
    case HealthSource::Gateway: return "gateway";
    case HealthSource::Sim: return "sim";
    case HealthSource::None: return "none";
  }
  return "unknown";
}

LoopClock parse_loop_clock(const std::string& text) {
  if (text == "realtime") return LoopClock::Realtime;
  if (text == "lockstep") return LoopClock::Lockstep;
  fail("loop clock '{}': expected realtime or lockstep", text);
}

void validate(const ServiceConfig& c) {
  ensure(!c.robot_yaml.empty(), "mato-mpc: no robot (give --robot or `robot:` in the config)");
  ensure(c.rate_hz > 0, "mato-mpc: rate_hz must be > 0");
  control::validate(c.state_bounds);
  const double period = 1.0 / c.rate_hz;
  const double solve = c.control.kind == control::ControllerKind::ConvexMpc
                           ? c.control.convex_mpc.solve_period
                           : c.control.centroidal_mpc.solve_period;
  ensure(
      solve >= period - 1e-12 || c.control.kind == control::ControllerKind::JointPd,
      "mato-mpc: the MPC re-solves every {} s, faster than the control period {} s (at most every tick)",
      solve, period);
}

}  // namespace mato::mpc_service
