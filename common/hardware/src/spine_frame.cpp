#include "mato/hardware/spine_frame.hpp"

#include <bit>
#include <limits>

namespace mato::hardware {
namespace {

static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559, "float32 required");

constexpr std::size_t kCommandDataWords = kCommandWords - 1;
constexpr std::size_t kReplyDataWords = kReplyWords - 1;

// Writes one [kind][leg] block of floats starting at word `first`; returns the next word.
std::size_t put_block(SpineBuffer& buffer, std::size_t first, const BoardValues& values) {
  for (const auto& kind : values)
    for (float value : kind) write_word(buffer, first++, std::bit_cast<std::uint32_t>(value));
  return first;
}

std::size_t get_block(const SpineBuffer& buffer, std::size_t first, BoardValues& values) {
  for (auto& kind : values)
    for (float& value : kind) value = std::bit_cast<float>(read_word(buffer, first++));
  return first;
}

}  // namespace

std::uint32_t read_word(const SpineBuffer& buffer, std::size_t index) {
  // Low 16-bit half first, each half most significant byte first.
  const std::size_t b = 4 * index;
  const std::uint32_t low = (std::uint32_t{buffer[b]} << 8) | buffer[b + 1];
  const std::uint32_t high = (std::uint32_t{buffer[b + 2]} << 8) | buffer[b + 3];
  return (high << 16) | low;
}

void write_word(SpineBuffer& buffer, std::size_t index, std::uint32_t word) {
  const std::size_t b = 4 * index;
  buffer[b] = static_cast<std::uint8_t>(word >> 8);
  buffer[b + 1] = static_cast<std::uint8_t>(word);
  buffer[b + 2] = static_cast<std::uint8_t>(word >> 24);
  buffer[b + 3] = static_cast<std::uint8_t>(word >> 16);
}

std::uint32_t xor_checksum(const SpineBuffer& buffer, std::size_t count) {
  std::uint32_t checksum = 0;
  for (std::size_t i = 0; i < count; ++i) checksum ^= read_word(buffer, i);
  return checksum;
}

SpineBuffer encode_command(const BoardCommand& command) {
  SpineBuffer buffer{};
  std::size_t word = 0;
  word = put_block(buffer, word, command.q_des);
  word = put_block(buffer, word, command.qd_des);
  word = put_block(buffer, word, command.kp);
  word = put_block(buffer, word, command.kd);
  word = put_block(buffer, word, command.tau_ff);
  for (std::int32_t flags : command.flags)
    write_word(buffer, word++, static_cast<std::uint32_t>(flags));
  write_word(buffer, word, xor_checksum(buffer, kCommandDataWords));
  return buffer;
}

Decoded<BoardCommand> decode_command(const SpineBuffer& buffer) {
  Decoded<BoardCommand> decoded;
  BoardCommand& command = decoded.frame;
  std::size_t word = 0;
  word = get_block(buffer, word, command.q_des);
  word = get_block(buffer, word, command.qd_des);
  word = get_block(buffer, word, command.kp);
  word = get_block(buffer, word, command.kd);
  word = get_block(buffer, word, command.tau_ff);
  for (std::int32_t& flags : command.flags)
    flags = static_cast<std::int32_t>(read_word(buffer, word++));
  decoded.received_checksum = read_word(buffer, word);
  decoded.computed_checksum = xor_checksum(buffer, kCommandDataWords);
  return decoded;
}

SpineBuffer encode_reply(const BoardReply& reply) {
  SpineBuffer buffer{};
  std::size_t word = 0;
  word = put_block(buffer, word, reply.q);
  word = put_block(buffer, word, reply.qd);
  for (std::int32_t flags : reply.flags)
    write_word(buffer, word++, static_cast<std::uint32_t>(flags));
  write_word(buffer, word, xor_checksum(buffer, kReplyDataWords));
  return buffer;
}

Decoded<BoardReply> decode_reply(const SpineBuffer& buffer) {
  Decoded<BoardReply> decoded;
  BoardReply& reply = decoded.frame;
  std::size_t word = 0;
  word = get_block(buffer, word, reply.q);
  word = get_block(buffer, word, reply.qd);
  for (std::int32_t& flags : reply.flags)
    flags = static_cast<std::int32_t>(read_word(buffer, word++));
  decoded.received_checksum = read_word(buffer, word);
  decoded.computed_checksum = xor_checksum(buffer, kReplyDataWords);
  return decoded;
}

}  // namespace mato::hardware
