#pragma once
// The Mini Cheetah spine-board SPI frames (robots.md; byte layout in docs/gateway.md).
//
// One full-duplex transfer of 132 bytes (66 16-bit words) per board per cycle. Both directions
// are sequences of little-endian 32-bit words whose 16-bit halves are each sent most
// significant byte first ("byte-swapped per 16-bit word"): the word 0x3F800000 (1.0f) is the
// bytes 00 00 3F 80 on the wire.
//
// Command (host -> board, 33 words = all 132 bytes): q_des, qd_des, kp, kd, tau_ff, each as
// [abad, hip, knee] x [leg a, leg b] floats, then flags[2] (int32), then the checksum: XOR of
// words 0..31.
// Reply (board -> host, 15 words = bytes 0..59 of the 132-byte receive buffer; bytes 60..131
// carry nothing): q, qd as above, flags[2], checksum = XOR of words 0..13.
//
// Values here are in the spine's units; spine_conversion.hpp maps them to mato's joints.
#include <array>
#include <cstddef>
#include <cstdint>

namespace mato::hardware {

inline constexpr int kSpineBoards = 2;
inline constexpr int kLegsPerBoard = 2;
inline constexpr std::size_t kSpineTransferBytes = 132;
inline constexpr std::size_t kCommandWords = 33;  // 32 data words + checksum
inline constexpr std::size_t kReplyWords = 15;    // 14 data words + checksum
inline constexpr std::size_t kReplyBytes = 4 * kReplyWords;

// The bytes of one transfer, in wire order.
using SpineBuffer = std::array<std::uint8_t, kSpineTransferBytes>;

// Spine flags per leg.
inline constexpr std::int32_t kFlagEnable = 1 << 0;
inline constexpr std::int32_t kFlagWimp = 1 << 1;  // low-torque mode

// [joint kind: abad, hip, knee][leg of the board: first, second]: the field order of the wire.
using BoardValues = std::array<std::array<float, kLegsPerBoard>, 3>;

struct BoardCommand {
  BoardValues q_des{}, qd_des{}, kp{}, kd{}, tau_ff{};
  std::array<std::int32_t, kLegsPerBoard> flags{};
};

struct BoardReply {
  BoardValues q{}, qd{};
  std::array<std::int32_t, kLegsPerBoard> flags{};
};

// A decoded frame with both checksums, so a caller can report a mismatch exactly.
template <typename Frame> struct Decoded {
  Frame frame;
  std::uint32_t received_checksum = 0;
  std::uint32_t computed_checksum = 0;
  bool valid() const { return received_checksum == computed_checksum; }
};

SpineBuffer encode_command(const BoardCommand& command);
Decoded<BoardCommand> decode_command(const SpineBuffer& buffer);
// Bytes 60..131 of the buffer are zero.
SpineBuffer encode_reply(const BoardReply& reply);
Decoded<BoardReply> decode_reply(const SpineBuffer& buffer);

// Word access in wire order (the 16-bit byte swap applied), for the codec and for tests.
std::uint32_t read_word(const SpineBuffer& buffer, std::size_t index);
void write_word(SpineBuffer& buffer, std::size_t index, std::uint32_t word);
// XOR of the first `count` words of the buffer.
std::uint32_t xor_checksum(const SpineBuffer& buffer, std::size_t count);

}  // namespace mato::hardware
