#include "gateway_config.hpp"

#include <filesystem>

namespace mato::gateway {
namespace {

void parse_spine(const YamlNode& node, GatewayConfig& c) {
  node.expect_only_keys({"devices", "speed_hz", "max_missed_replies"});
  if (auto devices = node.find("devices")) {
    if (devices->size() != hardware::kSpineBoards)
      devices->fail_here("expected 2 devices (board 0, board 1)");
    for (std::size_t b = 0; b < 2; ++b) c.spidev.devices[b] = devices->at(b).as<std::string>();
  }
  const int speed = node.get_or("speed_hz", static_cast<int>(c.spidev.speed_hz));
  if (speed <= 0) node["speed_hz"].fail_here("must be positive, got {}", speed);
  c.spidev.speed_hz = static_cast<std::uint32_t>(speed);
  c.spine_max_missed = node.get_or("max_missed_replies", c.spine_max_missed);
  if (c.spine_max_missed < 1) node["max_missed_replies"].fail_here("must be at least 1");
}

void parse_imu(const YamlNode& node, ImuConfig& imu) {
  node.expect_only_keys({"enabled", "port", "configure", "initial_baud", "baud", "async_port",
                         "rate_divisor", "base_from_sensor", "stale_after"});
  imu.enabled = node.get_or("enabled", imu.enabled);
  imu.port = node.get_or("port", imu.port);
  imu.configure = node.get_or("configure", imu.configure);
  imu.setup.initial_baud = node.get_or("initial_baud", imu.setup.initial_baud);
  imu.setup.baud = node.get_or("baud", imu.setup.baud);
  imu.setup.async_port = node.get_or("async_port", imu.setup.async_port);
  imu.setup.rate_divisor = node.get_or("rate_divisor", imu.setup.rate_divisor);
  imu.stale_after = node.get_or("stale_after", imu.stale_after);
  if (!(imu.stale_after > 0.0)) node["stale_after"].fail_here("must be positive");
  if (auto m = node.find("base_from_sensor")) {
    if (m->size() != 3)
      m->fail_here("expected 3 rows of 3 numbers (sensor axes in the base frame, row-major)");
    Mat3 r;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::vector<double> row = m->at(i).as_doubles(3);
      for (std::size_t j = 0; j < 3; ++j)
        r(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row[j];
    }
    if (!(r.transpose() * r).isIdentity(1e-6) || r.determinant() < 0.0)
      m->fail_here("is not a rotation matrix (orthonormal, determinant +1)");
    imu.mounting.base_from_sensor = r;
  }
}

void parse_realtime(const YamlNode& node, RealtimeOptions& rt) {
  node.expect_only_keys({"lock_memory", "fifo_priority", "cpu"});
  rt.lock_memory = node.get_or("lock_memory", rt.lock_memory);
  rt.fifo_priority = node.get_or("fifo_priority", rt.fifo_priority);
  if (rt.fifo_priority < 0 || rt.fifo_priority > 99)
    node["fifo_priority"].fail_here("must be 0..99");
  rt.cpu = node.get_or("cpu", rt.cpu);
}

}  // namespace

SpineMode parse_spine_mode(const std::string& text) {
  if (text == "spidev") return SpineMode::Spidev;
  if (text == "emulated") return SpineMode::Emulated;
  fail("--spine: expected spidev or emulated, got '{}'", text);
}

GatewayConfig load_gateway_config(const std::optional<std::string>& path,
                                  const std::string& default_robot_yaml) {
  GatewayConfig c;
  c.robot_yaml = default_robot_yaml;
  if (!path) return c;
  const YamlNode root = YamlNode::load_file(*path);
  root.expect_only_keys({"robot", "period", "status_rate", "realtime", "spine", "imu", "safety",
                         "estimator", "emulator", "dds", "estop_file"});
  const std::filesystem::path dir = std::filesystem::path(*path).parent_path();
  if (auto robot = root.find("robot")) {
    const std::filesystem::path p = robot->as<std::string>();
    c.robot_yaml = (p.is_absolute() ? p : dir / p).lexically_normal().string();
  }
  c.period = root.get_or("period", c.period);
  if (!(c.period >= 0.0005 && c.period <= 0.1))
    root["period"].fail_here("must be within 0.0005 .. 0.1 s");
  c.status_rate = root.get_or("status_rate", c.status_rate);
  if (!(c.status_rate > 0.0)) root["status_rate"].fail_here("must be positive");
  if (auto n = root.find("realtime")) parse_realtime(*n, c.realtime);
  if (auto n = root.find("spine")) parse_spine(*n, c);
  if (auto n = root.find("imu")) parse_imu(*n, c.imu);
  c.safety = root.find("safety");
  c.estimator = root.find("estimator");
  if (auto n = root.find("emulator")) {
    n->expect_only_keys({"spawn_height"});
    c.emulator_spawn_height = n->get_or("spawn_height", c.emulator_spawn_height);
  }
  if (auto n = root.find("estop_file")) {
    const std::filesystem::path p = n->as<std::string>();
    if (p.empty()) n->fail_here("must name a file");
    c.estop_file = (p.is_absolute() ? p : dir / p).lexically_normal().string();
  }
  if (auto n = root.find("dds")) c.dds = dds::DomainConfig::from_yaml(*n, dir);
  return c;
}

}  // namespace mato::gateway
