#include "mato/hardware/spine_conversion.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::hardware {
namespace {

constexpr std::array<const char*, 3> kKindNames = {"abad", "hip", "knee"};

// float32 for the wire, with -0 sent as +0 (0 times a negative sign is -0 in IEEE arithmetic;
// both are the same number, but one canonical pattern keeps frames and checksums predictable).
float wire_float(double value) { return static_cast<float>(value) + 0.0f; }

}  // namespace

SpineConversion::SpineConversion(const model::SpineConfig& config) {
  const std::array<const std::array<double, kNumLegs>*, 3> signs = {
      &config.abad_sign, &config.hip_sign, &config.knee_sign};
  const std::array<const std::array<double, kNumLegs>*, 3> offsets = {
      &config.abad_offset, &config.hip_offset, &config.knee_offset};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int kind = 0; kind < 3; ++kind) {
      const auto l = static_cast<std::size_t>(leg);
      const double sign = (*signs[static_cast<std::size_t>(kind)])[l];
      const double offset = (*offsets[static_cast<std::size_t>(kind)])[l];
      ensure(std::isfinite(sign) && sign != 0.0,
             "spine.{}_sign[{}] = {} must be finite and nonzero",
             kKindNames[static_cast<std::size_t>(kind)], leg, sign);
      ensure(std::isfinite(offset), "spine.{}_offset[{}] is not finite",
             kKindNames[static_cast<std::size_t>(kind)], leg);
      // The knee's "sign" divides positions and velocities (robots.md), the others multiply.
      const double ratio = kind == 2 ? 1.0 / sign : sign;
      maps_[static_cast<std::size_t>(joint_index(leg, kind))] = {ratio, offset};
    }
  }
}

BoardCommand SpineConversion::to_board(const JointCommand& command, int board) const {
  BoardCommand frame;
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = leg_of(board, slot);
    const auto s = static_cast<std::size_t>(slot);
    for (int kind = 0; kind < 3; ++kind) {
      const int j = joint_index(leg, kind);
      const auto k = static_cast<std::size_t>(kind);
      const JointMap& m = map(leg, kind);
      frame.q_des[k][s] = wire_float(m.ratio * command.q_des[j] + m.offset);
      frame.qd_des[k][s] = wire_float(m.ratio * command.qd_des[j]);
      frame.kp[k][s] = wire_float(command.kp[j] / (m.ratio * m.ratio));
      frame.kd[k][s] = wire_float(command.kd[j] / (m.ratio * m.ratio));
      frame.tau_ff[k][s] = wire_float(command.tau_ff[j] / m.ratio);
    }
    frame.flags[s] = command.flags[static_cast<std::size_t>(leg)];
  }
  return frame;
}

void SpineConversion::from_board(const BoardReply& reply, int board, JointMeasurement& out) const {
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = leg_of(board, slot);
    const auto s = static_cast<std::size_t>(slot);
    for (int kind = 0; kind < 3; ++kind) {
      const int j = joint_index(leg, kind);
      const auto k = static_cast<std::size_t>(kind);
      const JointMap& m = map(leg, kind);
      out.q[j] = (static_cast<double>(reply.q[k][s]) - m.offset) / m.ratio;
      out.qd[j] = static_cast<double>(reply.qd[k][s]) / m.ratio;
    }
    out.flags[static_cast<std::size_t>(leg)] = reply.flags[s];
  }
}

BoardJointState SpineConversion::to_spine_state(const JointVector& q, const JointVector& qd,
                                                int board) const {
  BoardJointState state;
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = leg_of(board, slot);
    for (int kind = 0; kind < 3; ++kind) {
      const int j = joint_index(leg, kind);
      const JointMap& m = map(leg, kind);
      state.q[static_cast<std::size_t>(kind)][static_cast<std::size_t>(slot)] =
          m.ratio * q[j] + m.offset;
      state.qd[static_cast<std::size_t>(kind)][static_cast<std::size_t>(slot)] = m.ratio * qd[j];
    }
  }
  return state;
}

void SpineConversion::torques_from_spine(
    const std::array<std::array<double, kLegsPerBoard>, 3>& spine_tau, int board,
    JointVector& tau) const {
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = leg_of(board, slot);
    for (int kind = 0; kind < 3; ++kind) {
      tau[joint_index(leg, kind)] =
          spine_tau[static_cast<std::size_t>(kind)][static_cast<std::size_t>(slot)] *
          map(leg, kind).ratio;
    }
  }
}

}  // namespace mato::hardware
