#pragma once
// One spine board as the host sees it over SPI, without hardware: it decodes each command
// frame, runs the board's joint law on the joint state it is given, and answers with the reply
// frame. Everything is in the spine's own units (spine_conversion.hpp maps to mato's joints);
// nothing here knows about a simulator, so the board logic is testable on its own.
//
// Per joint: tau = kp (q_des - q) + kd (qd_des - qd) + tau_ff, clamped to +-max_torque of its
// kind, or to +-wimp_torque when the leg's wimp flag is set; 0 when the leg is not enabled.
// A frame with a bad checksum is counted and ignored (the previous command stays in force).
#include <array>
#include <cstdint>

#include "mato/hardware/spine_conversion.hpp"
#include "mato/hardware/spine_frame.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::hardware {

struct SpineBoardLimits {
  std::array<double, 3> max_torque{17.0, 17.0, 26.0};  // abad, hip, knee (spine units)
  double wimp_torque = 6.0;
};

// The boards' limits for a robot: its YAML joint efforts in spine units (effort / |ratio|), so
// that the joint-side clamp is the YAML's, and the wimp limit as given.
SpineBoardLimits spine_board_limits(const model::RobotConfig& robot, double wimp_torque = 6.0);

using BoardTorques = std::array<std::array<double, kLegsPerBoard>, 3>;  // [kind][slot]

// The board's joint law for `command` at `state` (spine units), with its clamps and flags.
// The gateway evaluates it too: the spine reports no torque, so this is the measured effort.
BoardTorques board_torques(const BoardCommand& command, const BoardJointState& state,
                           const SpineBoardLimits& limits);

class SpineBoardEmulator {
 public:
  explicit SpineBoardEmulator(SpineBoardLimits limits = {}) : limits_(limits) {}

  // One full-duplex transfer: `received` is what the host sent, the return value is what
  // the host reads back (the reply to the state `state` measured before this command acts).
  SpineBuffer transfer(const SpineBuffer& received, const BoardJointState& state);

  // Joint torques of the command in force at `state`.
  BoardTorques torques(const BoardJointState& state) const {
    return board_torques(command_, state, limits_);
  }

  const BoardCommand& command() const { return command_; }
  std::uint64_t frames() const { return frames_; }
  std::uint64_t checksum_errors() const { return checksum_errors_; }
  const SpineBoardLimits& limits() const { return limits_; }

 private:
  SpineBoardLimits limits_;
  BoardCommand command_{};  // legs off until the first valid frame
  std::uint64_t frames_ = 0;
  std::uint64_t checksum_errors_ = 0;
};

}  // namespace mato::hardware
