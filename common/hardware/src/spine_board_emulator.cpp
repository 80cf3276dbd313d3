#include "mato/hardware/spine_board_emulator.hpp"

#include <algorithm>
#include <cmath>

namespace mato::hardware {

SpineBuffer SpineBoardEmulator::transfer(const SpineBuffer& received, const BoardJointState& state) {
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

BoardTorques SpineBoardEmulator::torques(const BoardJointState& state) const {
  BoardTorques tau{};
  for (std::size_t s = 0; s < kLegsPerBoard; ++s) {
    const std::int32_t flags = command_.flags[s];
    if ((flags & kFlagEnable) == 0) continue;  // disabled leg: no torque
    for (std::size_t k = 0; k < 3; ++k) {
      const double limit = (flags & kFlagWimp) != 0 ? limits_.wimp_torque : limits_.max_torque[k];
      const double t = command_.kp[k][s] * (command_.q_des[k][s] - state.q[k][s]) +
                       command_.kd[k][s] * (command_.qd_des[k][s] - state.qd[k][s]) + command_.tau_ff[k][s];
      // A NaN in a frame that passed its checksum must not reach a motor.
      tau[k][s] = std::isfinite(t) ? std::clamp(t, -limit, limit) : 0.0;
    }
  }
  return tau;
}

}  // namespace mato::hardware
