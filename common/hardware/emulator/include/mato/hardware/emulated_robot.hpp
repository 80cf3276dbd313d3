#pragma once
// The whole robot without hardware: two emulated spine boards and a VN-100 on the ODE
// simulator. The gateway talks to it exactly as to the robot: 132-byte SPI transfers over
// local sockets (one per board) and VN-100 binary packets on a pseudo-terminal it opens like a
// serial port. Each time both boards have received a command, the physics advances one cycle;
// at every physics step each board's joint law (spine_board_emulator.hpp, in spine units)
// gives the joint torques from the simulator's joint state. Then one IMU packet is written.
//
// Not thread-safe and without a thread of its own: the caller runs serve() in a loop on one
// thread (the gateway runs it on a thread next to its real-time loop).
#include <array>
#include <cstdint>
#include <string>

#include "mato/core/clock.hpp"
#include "mato/hardware/file_descriptor.hpp"
#include "mato/hardware/imu.hpp"
#include "mato/hardware/spine_board_emulator.hpp"
#include "mato/hardware/spine_conversion.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/sim/world.hpp"

namespace mato::hardware {

struct EmulatedRobotOptions {
  sim::SimConfig sim;
  motion::Terrain terrain = motion::Terrain::flat();
  double cycle = 0.002;       // s of physics per command cycle (the gateway's period)
  double spawn_height = 0.0;  // m above the standing height; 0: standing on the ground
  double wimp_torque = 6.0;   // N m, spine units (robots.md)
  ImuMounting imu_mounting;
};

class EmulatedRobot {
 public:
  // The boards' torque limits are the robot YAML's joint efforts in spine units.
  EmulatedRobot(const model::Robot& robot, EmulatedRobotOptions options);

  // The gateway's ends of the two SPI sockets (board 0, board 1); can be taken once.
  std::array<FileDescriptor, kSpineBoards> take_host_spi();
  // The pseudo-terminal the gateway opens as the VN-100's serial port.
  const std::string& imu_device() const { return imu_device_; }

  // Handles the transfers that arrive within `timeout`; returns true if the physics stepped.
  bool serve(Nanoseconds timeout);

  const sim::World& world() const { return world_; }
  const SpineBoardEmulator& board(int b) const { return boards_.at(static_cast<std::size_t>(b)); }
  std::uint64_t cycles() const { return cycles_; }
  std::uint64_t imu_packets_dropped() const { return imu_dropped_; }

 private:
  void handle_transfer(int board);
  void step_cycle();
  void write_imu();

  SpineConversion conversion_;
  EmulatedRobotOptions options_;
  sim::World world_;
  std::array<SpineBoardEmulator, kSpineBoards> boards_;
  std::array<FileDescriptor, kSpineBoards> board_ends_, host_ends_;
  std::array<bool, kSpineBoards> commanded_{};
  FileDescriptor pty_master_, pty_slave_;
  std::string imu_device_;
  int steps_per_cycle_ = 1;
  std::uint64_t cycles_ = 0;
  std::uint64_t imu_dropped_ = 0;
};

}  // namespace mato::hardware
