#pragma once
// mato-gateway's configuration: an optional YAML file (schema in docs/gateway.md; the shipped
// one is services/gateway/gateway.yaml) with defaults for everything, then command-line
// overrides. The robot's own facts (limits, spine table, URDF) come from the robot YAML.
#include <optional>
#include <string>

#include "mato/core/realtime.hpp"
#include "mato/core/yaml.hpp"
#include "mato/dds/domain.hpp"
#include "mato/hardware/imu.hpp"
#include "mato/hardware/spi_transport.hpp"

namespace mato::gateway {

enum class SpineMode { Spidev, Emulated };

struct ImuConfig {
  bool enabled = true;
  std::string port = "/dev/ttyUSB0";  // chosen: a USB serial adapter on the bench
  bool configure = true;              // send the VN-100 setup commands at start
  hardware::Vn100Setup setup;
  hardware::ImuMounting mounting;
  double stale_after = 0.05;  // s without a packet -> no orientation
};

struct GatewayConfig {
  std::string robot_yaml;     // absolute, or relative to the config file
  double period = 0.002;      // s (500 Hz)
  double status_rate = 10.0;  // GatewayStatus per second (and on mode changes)
  RealtimeOptions realtime{.lock_memory = true, .fifo_priority = 80};
  SpineMode spine_mode = SpineMode::Spidev;
  hardware::SpidevOptions spidev;
  int spine_max_missed = 5;  // exchanges in a row without a good reply -> no joints
  ImuConfig imu;
  std::optional<YamlNode> safety;  // parsed once the robot's limits are known
  std::optional<YamlNode> estimator;
  double emulator_spawn_height = 0.0;  // m above standing, --spine emulated only
  std::string estop_file;              // the persisted e-stop latch; empty: the state directory's
                                       // mato-gateway.estop (services/common/state_directory.hpp)
  dds::DomainConfig dds = dds::DomainConfig::from_environment();
};

// Defaults, or the file's values over them. Throws mato::Error naming file, line and field.
GatewayConfig load_gateway_config(const std::optional<std::string>& path,
                                  const std::string& default_robot_yaml);

SpineMode parse_spine_mode(const std::string& text);

}  // namespace mato::gateway
