#include "mato/hardware/spine_link.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mato/core/error.hpp"

namespace mato::hardware {
namespace {

bool all_finite(const BoardReply& reply) {
  for (const auto* block : {&reply.q, &reply.qd})
    for (const auto& kind : *block)
      for (float value : kind)
        if (!std::isfinite(value)) return false;
  return true;
}

bool all_zero(const SpineBuffer& rx) {
  return std::all_of(rx.begin(), rx.begin() + kReplyBytes, [](std::uint8_t b) { return b == 0; });
}

bool same_reply(const SpineBuffer& a, const SpineBuffer& b) {
  return std::equal(a.begin(), a.begin() + kReplyBytes, b.begin());
}

// Position margin beyond the YAML's joint_limits. Those are operating limits, set inside the
// URDF's hard stops (on the Mini Cheetah up to 0.3 rad inside: knee lower -0.2 against the
// stop at -0.5); a disabled or falling leg can be pushed onto its stop, and that is a true
// measurement the estimator and the safety layer must see. 0.35 rad covers the stops plus their
// compliance; a reading beyond is not a place the joint can be, so the data is wrong. (The
// all-zero frame, whose knee decodes to 2.797 rad, is refused by its own check.)
constexpr double kPositionMargin = 0.35;  // rad
// Velocity bound as a multiple of the YAML's velocity limit: the motors' no-load speeds are
// 1.8 x those limits (80 / 45, 51.4 / 29 rad/s); a joint back-driven by an impact stays below
// 3 x, while a garbage float (1e30) or a corrupted exponent is far beyond.
constexpr double kVelocityFactor = 3.0;

}  // namespace

ReplyBounds ReplyBounds::from_robot(const model::RobotConfig& robot) {
  ReplyBounds bounds;
  for (int j = 0; j < kNumJoints; ++j) {
    const model::JointLimitConfig& limit =
        robot.joint_limits[static_cast<std::size_t>(j % kJointsPerLeg)];
    bounds.q_lower[j] = limit.lower - kPositionMargin;
    bounds.q_upper[j] = limit.upper + kPositionMargin;
    bounds.qd_max[j] = kVelocityFactor * limit.velocity;
  }
  return bounds;
}

SpineLink::SpineLink(std::unique_ptr<SpiTransport> transport, SpineConversion conversion,
                     ReplyBounds bounds)
    : transport_(std::move(transport)), conversion_(conversion), bounds_(std::move(bounds)) {
  ensure(transport_ != nullptr, "SpineLink: no transport");
  last_reply_.fill(-std::numeric_limits<double>::infinity());
}

bool SpineLink::exchange(const JointCommand& command, double now) {
  ++counters_.cycles;
  bool all_good = true;
  for (int board = 0; board < kSpineBoards; ++board) {
    const auto b = static_cast<std::size_t>(board);
    ++missed_[b];  // until this exchange proves otherwise
    const SpineBuffer previous_tx = tx_[b];
    const SpineBuffer previous_rx = rx_[b];
    tx_[b] = encode_command(conversion_.to_board(command, board));
    const bool command_changed = tx_[b] != previous_tx;
    rx_[b].fill(0);
    if (!transport_->transfer(board, tx_[b], rx_[b])) {
      ++counters_.transfer_errors;
      all_good = false;
      continue;
    }
    const Decoded<BoardReply> reply = decode_reply(rx_[b]);
    if (!reply.valid()) {
      ++counters_.checksum_errors;
      all_good = false;
      continue;
    }
    if (!all_finite(reply.frame)) {
      ++counters_.invalid_replies;
      all_good = false;
      continue;
    }
    // Frozen: the same bytes as the previous reply although the command changed.
    if (same_reply(rx_[b], previous_rx) && counters_.cycles > 1) {
      if (command_changed) ++same_reply_[b];
    } else {
      same_reply_[b] = 0;
    }
    JointMeasurement converted = measurement_;
    if (std::uint64_t* counter = implausible(board, reply.frame, converted)) {
      ++*counter;
      all_good = false;
      continue;
    }
    measurement_ = converted;
    last_reply_[b] = now;
    missed_[b] = 0;
  }
  return all_good;
}

std::uint64_t* SpineLink::implausible(int board, const BoardReply& reply,
                                      JointMeasurement& converted) {
  const auto b = static_cast<std::size_t>(board);
  if (all_zero(rx_[b])) return &counters_.zero_replies;
  if (same_reply_[b] >= kFrozenReplyCycles) return &counters_.frozen_replies;
  conversion_.from_board(reply, board, converted);
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = leg_of(board, slot);
    for (int kind = 0; kind < kJointsPerLeg; ++kind) {
      const int j = joint_index(leg, kind);
      if (!(converted.q[j] >= bounds_.q_lower[j] && converted.q[j] <= bounds_.q_upper[j]) ||
          !(std::abs(converted.qd[j]) <= bounds_.qd_max[j]))
        return &counters_.out_of_range_replies;
    }
  }
  return nullptr;
}

double SpineLink::measurement_age(double now) const {
  return now - std::min(last_reply_[0], last_reply_[1]);
}

}  // namespace mato::hardware
