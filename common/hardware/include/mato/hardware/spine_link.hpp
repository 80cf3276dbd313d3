#pragma once
// One SPI cycle with both spine boards: encode the command for each board, transfer, decode the
// replies. A reply with a bad checksum (or a failed transfer) is counted and discarded: the
// legs of that board keep their last good measurement, and its age tells the caller how stale
// it is. A reply whose checksum matches but which holds a NaN or Inf is discarded the same way,
// and so is one that a good checksum cannot vouch for:
//  * every word zero: MISO stuck low reads as all zero bytes, and the XOR of zeros is zero;
//  * the same bytes for kFrozenReplyCycles exchanges in a row while the commands sent changed
//    (a board whose SPI slave stopped refreshing its transmit buffer);
//  * a joint position or velocity outside ReplyBounds (limits plus margins).
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>

#include "mato/hardware/joint_types.hpp"
#include "mato/hardware/spi_transport.hpp"
#include "mato/hardware/spine_conversion.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::hardware {

struct SpineCounters {
  std::uint64_t cycles = 0;
  std::uint64_t transfer_errors = 0;  // transport failures (both boards summed)
  std::uint64_t checksum_errors = 0;  // replies discarded for a bad checksum
  std::uint64_t invalid_replies = 0;  // good checksum but a NaN or Inf inside: discarded too
  std::uint64_t zero_replies = 0;     // every word zero: discarded
  std::uint64_t frozen_replies = 0;   // identical for kFrozenReplyCycles while commands changed
  std::uint64_t out_of_range_replies = 0;  // a joint beyond ReplyBounds: discarded
};

// How many identical replies in a row, while the commands change, a board may send before
// they are discarded: 50 exchanges = 100 ms at 500 Hz. A live board's replies change every
// cycle under a changing command (the velocity estimate of a driven joint is never exactly
// constant, and a command that changes is driving); a robot standing perfectly still can repeat
// its encoder counts for a few cycles, so N must not be small. 100 ms is the longest the
// gateway should act on a state that may be dead, and well under the time a falling robot
// needs to reach the ground.
inline constexpr int kFrozenReplyCycles = 50;

// Plausible measurements, per joint in the model's convention. A reply of a board with a joint
// outside them is discarded.
struct ReplyBounds {
  JointVector q_lower = JointVector::Constant(-1e9);
  JointVector q_upper = JointVector::Constant(1e9);
  JointVector qd_max = JointVector::Constant(1e9);  // |qd| bound

  // From the robot YAML's joint_limits, widened (constants in spine_link.cpp, with reasons).
  static ReplyBounds from_robot(const model::RobotConfig& robot);
};

class SpineLink {
 public:
  SpineLink(std::unique_ptr<SpiTransport> transport, SpineConversion conversion,
            ReplyBounds bounds = {});

  // Sends `command` to both boards at time `now` (monotonic seconds). Returns true if both
  // replies were good.
  bool exchange(const JointCommand& command, double now);

  // The latest good measurement of every leg.
  const JointMeasurement& measurement() const { return measurement_; }
  // Time of the last good reply of each board (-inf before the first).
  double last_reply(int board) const { return last_reply_.at(static_cast<std::size_t>(board)); }
  // Seconds since the older of the two boards' last good replies (inf before both replied).
  double measurement_age(double now) const;
  // Exchanges in a row without a good reply, for the board that has gone longest (a count of
  // requests, so a late cycle of the caller's loop is not mistaken for a silent board; before
  // the first good reply it counts every exchange and is never 0).
  std::uint64_t missed_in_a_row() const { return std::max(missed_[0], missed_[1]); }
  const SpineCounters& counters() const { return counters_; }
  const SpiTransport& transport() const { return *transport_; }
  const SpineConversion& conversion() const { return conversion_; }
  // The raw bytes of the last transfer with a board (for bench logging).
  const SpineBuffer& last_sent(int board) const { return tx_.at(static_cast<std::size_t>(board)); }
  const SpineBuffer& last_received(int board) const {
    return rx_.at(static_cast<std::size_t>(board));
  }

 private:
  std::unique_ptr<SpiTransport> transport_;
  // The reason to discard a reply that passed the checksum, or nullptr to take it.
  std::uint64_t* implausible(int board, const BoardReply& reply, JointMeasurement& converted);

  SpineConversion conversion_;
  ReplyBounds bounds_;
  JointMeasurement measurement_;
  std::array<int, kSpineBoards>
      same_reply_{};  // identical replies in a row under changing commands
  std::array<double, kSpineBoards> last_reply_;
  std::array<std::uint64_t, kSpineBoards> missed_{1, 1};
  std::array<SpineBuffer, kSpineBoards> tx_{}, rx_{};
  SpineCounters counters_;
};

}  // namespace mato::hardware
