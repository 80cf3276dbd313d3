#include "mato/hardware/spine_board_emulator.hpp"

#include <algorithm>
#include <cmath>

#include "mato/core/error.hpp"

namespace mato::hardware {

SpineBoardLimits spine_board_limits(const model::RobotConfig& robot, double wimp_torque) {
  ensure(robot.spine.has_value(), "robot '{}' has no spine table in its YAML", robot.robot);
  const SpineConversion conversion(*robot.spine);
  SpineBoardLimits limits;
  for (int kind = 0; kind < 3; ++kind)
    limits.max_torque[static_cast<std::size_t>(kind)] =
        robot.joint_limits[static_cast<std::size_t>(kind)].effort /
        std::abs(conversion.map(0, kind).ratio);
  limits.wimp_torque = wimp_torque;
  return limits;
}

SpineBuffer SpineBoardEmulator::transfer(const SpineBuffer& received,
                                         const BoardJointState& state) {
  ++frames_;
  const Decoded<BoardCommand> decoded = decode_command(received);
  if (decoded.valid()) {
    command_ = decoded.frame;
  } else {
    ++checksum_errors_;
  }
  BoardReply reply;
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t s = 0; s < kLegsPerBoard; ++s) {
      reply.q[k][s] = static_cast<float>(state.q[k][s]);
      reply.qd[k][s] = static_cast<float>(state.qd[k][s]);
    }
  }
  reply.flags = command_.flags;
  return encode_reply(reply);
}

BoardTorques board_torques(const BoardCommand& command, const BoardJointState& state,
                           const SpineBoardLimits& limits) {
  BoardTorques tau{};
  for (std::size_t s = 0; s < kLegsPerBoard; ++s) {
    const std::int32_t flags = command.flags[s];
    if ((flags & kFlagEnable) == 0) continue;  // disabled leg: no torque
    for (std::size_t k = 0; k < 3; ++k) {
      const double limit = (flags & kFlagWimp) != 0 ? limits.wimp_torque : limits.max_torque[k];
      const double t = command.kp[k][s] * (command.q_des[k][s] - state.q[k][s]) +
                       command.kd[k][s] * (command.qd_des[k][s] - state.qd[k][s]) +
                       command.tau_ff[k][s];
      // A NaN in a frame that passed its checksum must not reach a motor.
      tau[k][s] = std::isfinite(t) ? std::clamp(t, -limit, limit) : 0.0;
    }
  }
  return tau;
}

}  // namespace mato::hardware
