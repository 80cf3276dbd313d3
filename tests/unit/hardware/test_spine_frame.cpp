// Spine frames against byte vectors worked out by hand from the protocol (robots.md): float32
// little-endian words, each 16-bit half sent most significant byte first, XOR checksums over
// 32 (command) and 14 (reply) words. Expected bytes are written out literally, not produced by
// the encoder.
#include <gtest/gtest.h>

#include "mato/hardware/spine_frame.hpp"

namespace mato::hardware {
namespace {

// Sets bytes [offset, offset + 4) of an all-zero buffer.
void put(SpineBuffer& buffer, std::size_t offset, std::array<std::uint8_t, 4> bytes) {
  for (std::size_t i = 0; i < 4; ++i) buffer[offset + i] = bytes[i];
}

TEST(SpineFrame, WordIsLittleEndianWithEachHalfByteSwapped) {
  SpineBuffer buffer{};
  write_word(buffer, 0, 0x3F800000u);  // 1.0f
  write_word(buffer, 1, 0x3DCCCCCDu);  // 0.1f
  EXPECT_EQ(buffer[0], 0x00);
  EXPECT_EQ(buffer[1], 0x00);
  EXPECT_EQ(buffer[2], 0x3F);
  EXPECT_EQ(buffer[3], 0x80);
  EXPECT_EQ(buffer[4], 0xCC);
  EXPECT_EQ(buffer[5], 0xCD);
  EXPECT_EQ(buffer[6], 0x3D);
  EXPECT_EQ(buffer[7], 0xCC);
  EXPECT_EQ(read_word(buffer, 0), 0x3F800000u);
  EXPECT_EQ(read_word(buffer, 1), 0x3DCCCCCDu);
}

TEST(SpineFrame, CommandOfZerosAndOneFloat) {
  BoardCommand command;
  command.q_des[0][0] = 1.0f;  // word 0
  command.flags = {1, 0};      // words 30, 31
  SpineBuffer expected{};
  put(expected, 0, {0x00, 0x00, 0x3F, 0x80});
  put(expected, 120, {0x00, 0x01, 0x00, 0x00});
  // checksum 0x3F800000 ^ 0x00000001 = 0x3F800001
  put(expected, 128, {0x00, 0x01, 0x3F, 0x80});
  EXPECT_EQ(encode_command(command), expected);
}

TEST(SpineFrame, CommandFieldOrder) {
  BoardCommand command;
  command.q_des[1][1] = 0.1f;    // q_des_hip[1]: word 3, bytes 12..15
  command.kd[1][0] = 0.5f;       // kd_hip[0]: word 18 + 2 = 20, bytes 80..83
  command.tau_ff[2][1] = -2.5f;  // tau_knee_ff[1]: word 24 + 5 = 29, bytes 116..119
  command.flags = {0, 3};        // flags[1]: word 31, bytes 124..127
  SpineBuffer expected{};
  put(expected, 12, {0xCC, 0xCD, 0x3D, 0xCC});
  put(expected, 80, {0x00, 0x00, 0x3F, 0x00});
  put(expected, 116, {0x00, 0x00, 0xC0, 0x20});
  put(expected, 124, {0x00, 0x03, 0x00, 0x00});
  // 0x3DCCCCCD ^ 0x3F000000 ^ 0xC0200000 ^ 0x00000003 = 0xC2ECCCCE
  put(expected, 128, {0xCC, 0xCE, 0xC2, 0xEC});
  EXPECT_EQ(encode_command(command), expected);

  const Decoded<BoardCommand> decoded = decode_command(expected);
  EXPECT_TRUE(decoded.valid());
  EXPECT_EQ(decoded.received_checksum, 0xC2ECCCCEu);
  EXPECT_EQ(decoded.frame.q_des[1][1], 0.1f);
  EXPECT_EQ(decoded.frame.kd[1][0], 0.5f);
  EXPECT_EQ(decoded.frame.tau_ff[2][1], -2.5f);
  EXPECT_EQ(decoded.frame.flags[1], 3);
  EXPECT_EQ(decoded.frame.q_des[0][0], 0.0f);
}

// A reply as a board would put it in the host's 132-byte receive buffer: 15 words at the start,
// whatever after them.
SpineBuffer hand_built_reply() {
  SpineBuffer buffer;
  buffer.fill(0xAA);  // bytes 60..131 are not part of the reply
  for (std::size_t i = 0; i < kReplyBytes; ++i) buffer[i] = 0;
  put(buffer, 0, {0x00, 0x00, 0x3F, 0x80});   // q_abad[0] = 1.0
  put(buffer, 44, {0x00, 0x00, 0xC0, 0x20});  // qd_knee[1] = -2.5 (word 6 + 5 = 11)
  put(buffer, 48, {0x00, 0x01, 0x00, 0x00});  // flags[0] = 1
  put(buffer, 52, {0x00, 0x03, 0x00, 0x00});  // flags[1] = 3
  // 0x3F800000 ^ 0xC0200000 ^ 1 ^ 3 = 0xFFA00002
  put(buffer, 56, {0x00, 0x02, 0xFF, 0xA0});
  return buffer;
}

TEST(SpineFrame, ReplyDecodesFromHandBuiltBytes) {
  const Decoded<BoardReply> decoded = decode_reply(hand_built_reply());
  ASSERT_TRUE(decoded.valid());
  EXPECT_EQ(decoded.frame.q[0][0], 1.0f);
  EXPECT_EQ(decoded.frame.qd[2][1], -2.5f);
  EXPECT_EQ(decoded.frame.flags[0], 1);
  EXPECT_EQ(decoded.frame.flags[1], 3);
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t s = 0; s < 2; ++s) {
      if (!(k == 0 && s == 0)) {
        EXPECT_EQ(decoded.frame.q[k][s], 0.0f);
      }
      if (!(k == 2 && s == 1)) {
        EXPECT_EQ(decoded.frame.qd[k][s], 0.0f);
      }
    }
  }
}

TEST(SpineFrame, ReplyEncodesToHandBuiltBytes) {
  BoardReply reply;
  reply.q[0][0] = 1.0f;
  reply.qd[2][1] = -2.5f;
  reply.flags = {1, 3};
  SpineBuffer expected = hand_built_reply();
  for (std::size_t i = kReplyBytes; i < expected.size(); ++i) expected[i] = 0;
  EXPECT_EQ(encode_reply(reply), expected);
}

TEST(SpineFrame, ReplyChecksumMismatchIsReportedExactly) {
  SpineBuffer buffer = hand_built_reply();
  buffer[3] ^= 0x01;  // q_abad[0] becomes 0x3F810000
  const Decoded<BoardReply> decoded = decode_reply(buffer);
  EXPECT_FALSE(decoded.valid());
  EXPECT_EQ(decoded.received_checksum, 0xFFA00002u);
  EXPECT_EQ(decoded.computed_checksum, 0xFFA10002u);

  // The checksum word itself corrupted.
  SpineBuffer bad_checksum = hand_built_reply();
  bad_checksum[56] = 0xFF;
  EXPECT_FALSE(decode_reply(bad_checksum).valid());
}

TEST(SpineFrame, ReplyIgnoresBytesAfterTheFifteenthWord) {
  SpineBuffer buffer = hand_built_reply();
  for (std::size_t i = kReplyBytes; i < buffer.size(); ++i)
    buffer[i] = static_cast<std::uint8_t>(i);
  EXPECT_TRUE(decode_reply(buffer).valid());
}

TEST(SpineFrame, CommandChecksumCoversEveryDataWordButNotItself) {
  BoardCommand command;
  command.kp[2][0] = 33.0f;
  const SpineBuffer good = encode_command(command);
  for (std::size_t byte = 0; byte < 128; ++byte) {
    SpineBuffer bad = good;
    bad[byte] ^= 0x10;
    EXPECT_FALSE(decode_command(bad).valid()) << "byte " << byte;
  }
}

TEST(SpineFrame, CommandRoundTripIsExact) {
  BoardCommand command;
  float value = -3.0f;
  for (auto* block : {&command.q_des, &command.qd_des, &command.kp, &command.kd, &command.tau_ff})
    for (auto& kind : *block)
      for (float& v : kind) v = (value += 0.37f);
  command.flags = {kFlagEnable, kFlagEnable | kFlagWimp};
  const Decoded<BoardCommand> decoded = decode_command(encode_command(command));
  ASSERT_TRUE(decoded.valid());
  EXPECT_EQ(decoded.frame.q_des, command.q_des);
  EXPECT_EQ(decoded.frame.qd_des, command.qd_des);
  EXPECT_EQ(decoded.frame.kp, command.kp);
  EXPECT_EQ(decoded.frame.kd, command.kd);
  EXPECT_EQ(decoded.frame.tau_ff, command.tau_ff);
  EXPECT_EQ(decoded.frame.flags, command.flags);
}

}  // namespace
}  // namespace mato::hardware
