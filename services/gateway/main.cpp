// mato-gateway: the Mini Cheetah hardware gateway (docs/gateway.md).
//   mato-gateway [--config FILE] [--spine spidev|emulated] ...   run the real-time loop
//   mato-gateway encode < commands.jsonl                          bytes each board receives
//   mato-gateway decode < replies.txt                             replies back to joint values
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "gateway.hpp"
#include "inspect.hpp"
#include "mato/core/log.hpp"
#include "mato/model/robot_config.hpp"
#include "state_directory.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "mato-gateway: Mini Cheetah hardware gateway (DDS <-> spine SPI + VN-100, with the safety layer)",
      "mato-gateway"};
  app.require_subcommand(0, 1);
  std::optional<std::string> config_path;
  std::string robot_yaml;
  std::string spine = "spidev";
  std::string spi0, spi1, imu_port, estop_file, log_level = "info";
  bool no_imu = false;
  std::optional<double> duration;
  std::optional<int> fifo_priority;
  app.add_option("--config", config_path,
                 "gateway YAML (defaults for every entry; docs/gateway.md)");
  app.add_option("--robot", robot_yaml,
                 "robot YAML (default: the config's, else the shipped Mini Cheetah)");
  app.add_option("--spine", spine,
                 "spidev (the robot) or emulated (the simulator behind the same bytes)")
      ->check(CLI::IsMember({"spidev", "emulated"}));
  app.add_option("--spi-device0", spi0, "spidev of board 0 (legs FR, FL)");
  app.add_option("--spi-device1", spi1, "spidev of board 1 (legs HR, HL)");
  app.add_option("--imu-port", imu_port, "serial port of the VN-100");
  app.add_option(
      "--estop-file", estop_file,
      "the persisted e-stop latch (default: the config's, else $STATE_DIRECTORY/mato-gateway.estop)");
  app.add_flag("--no-imu", no_imu, "run without an IMU (needs safety.require_orientation: false)");
  app.add_option("--fifo-priority", fifo_priority, "SCHED_FIFO priority of the loop, 0 for none")
      ->check(mato::service::whole_number_in(0, 99));
  app.add_option("--duration", duration, "stop after this many seconds (tests)")
      ->check(mato::service::seconds_in(0.0, 1e6));
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");
  CLI::App* encode = app.add_subcommand(
      "encode", "JSON JointCommand lines on stdin -> 'board0 <hex>', 'board1 <hex>'");
  CLI::App* decode = app.add_subcommand(
      "decode", "'board0 <hex>' / 'board1 <hex>' reply lines -> JSON q, qd, flags");
  for (CLI::App* sub : {encode, decode})
    sub->add_option("--robot", robot_yaml, "robot YAML with the spine table");
  mato::service::add_version_flag(app);
  if (const auto status = mato::service::parse_command_line(app, argc, argv)) return *status;

  try {
    mato::setup_logging("mato-gateway", log_level);
    mato::gateway::GatewayConfig config =
        mato::gateway::load_gateway_config(config_path, MATO_DEFAULT_ROBOT_YAML);
    if (!robot_yaml.empty()) config.robot_yaml = robot_yaml;
    if (encode->parsed() || decode->parsed()) {
      const mato::model::RobotConfig robot = mato::model::load_robot_config(config.robot_yaml);
      mato::ensure(robot.spine.has_value(), "{}: no spine table", config.robot_yaml);
      const mato::hardware::SpineConversion conversion(*robot.spine);
      return encode->parsed()
                 ? mato::gateway::run_encode(std::cin, std::cout, std::cerr, conversion)
                 : mato::gateway::run_decode(std::cin, std::cout, std::cerr, conversion);
    }
    config.spine_mode = mato::gateway::parse_spine_mode(spine);
    if (!spi0.empty()) config.spidev.devices[0] = spi0;
    if (!spi1.empty()) config.spidev.devices[1] = spi1;
    if (!imu_port.empty()) config.imu.port = imu_port;
    if (no_imu) config.imu.enabled = false;
    if (!estop_file.empty()) config.estop_file = estop_file;
    if (config.estop_file.empty())
      config.estop_file = (mato::service::state_directory() / "mato-gateway.estop").string();
    if (fifo_priority) config.realtime.fifo_priority = *fifo_priority;
    mato::gateway::Gateway gateway(std::move(config));
    return gateway.run(duration);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mato-gateway: %s\n", e.what());
    return 2;
  }
}
