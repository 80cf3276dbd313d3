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

}  // namespace

SpineLink::SpineLink(std::unique_ptr<SpiTransport> transport, SpineConversion conversion)
    : transport_(std::move(transport)), conversion_(conversion) {
  ensure(transport_ != nullptr, "SpineLink: no transport");
  last_reply_.fill(-std::numeric_limits<double>::infinity());
}

bool SpineLink::exchange(const JointCommand& command, double now) {
  ++counters_.cycles;
  bool all_good = true;
  for (int board = 0; board < kSpineBoards; ++board) {
    const auto b = static_cast<std::size_t>(board);
    ++missed_[b];  // until this exchange proves otherwise
    tx_[b] = encode_command(conversion_.to_board(command, board));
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
    conversion_.from_board(reply.frame, board, measurement_);
    last_reply_[b] = now;
    missed_[b] = 0;
  }
  return all_good;
}

double SpineLink::measurement_age(double now) const {
  return now - std::min(last_reply_[0], last_reply_[1]);
}

}  // namespace mato::hardware
