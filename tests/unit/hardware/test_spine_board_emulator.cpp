// The emulated board: the spine's joint law with its clamps and flags, checksum handling, and
// the reply it builds, checked by hand and through the codec.
#include <gtest/gtest.h>

#include "mato/hardware/spine_board_emulator.hpp"

namespace mato::hardware {
namespace {

BoardJointState state_at(double q, double qd) {
  BoardJointState s;
  for (auto& kind : s.q) kind.fill(q);
  for (auto& kind : s.qd) kind.fill(qd);
  return s;
}

BoardCommand pd_command(std::int32_t flags0, std::int32_t flags1) {
  BoardCommand c;
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t s = 0; s < 2; ++s) {
      c.q_des[k][s] = 1.0f;
      c.qd_des[k][s] = 0.5f;
      c.kp[k][s] = 10.0f;
      c.kd[k][s] = 2.0f;
      c.tau_ff[k][s] = 0.25f;
    }
  c.flags = {flags0, flags1};
  return c;
}

TEST(SpineBoardEmulator, LegsAreOffUntilTheFirstValidFrame) {
  SpineBoardEmulator board;
  const BoardTorques tau = board.torques(state_at(0.0, 0.0));
  for (const auto& kind : tau)
    for (double t : kind) EXPECT_EQ(t, 0.0);
}

TEST(SpineBoardEmulator, JointLawByHand) {
  SpineBoardEmulator board;
  board.transfer(encode_command(pd_command(kFlagEnable, kFlagEnable)), state_at(0.0, 0.0));
  // 10 (1 - 0.8) + 2 (0.5 - (-0.25)) + 0.25 = 2 + 1.5 + 0.25 = 3.75
  const BoardTorques tau = board.torques(state_at(0.8, -0.25));
  for (const auto& kind : tau)
    for (double t : kind) EXPECT_DOUBLE_EQ(t, 3.75);
}

TEST(SpineBoardEmulator, ClampsToTheJointLimitAndToWimpMode) {
  SpineBoardEmulator board(SpineBoardLimits{{17.0, 17.0, 26.0}, 6.0});
  board.transfer(encode_command(pd_command(kFlagEnable, kFlagEnable | kFlagWimp)),
                 state_at(0.0, 0.0));
  // q = -9: 10 * 10 + 2 * 0.5 + 0.25 = 101.25 -> clamped.
  const BoardTorques up = board.torques(state_at(-9.0, 0.0));
  EXPECT_DOUBLE_EQ(up[0][0], 17.0);
  EXPECT_DOUBLE_EQ(up[1][0], 17.0);
  EXPECT_DOUBLE_EQ(up[2][0], 26.0);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(up[k][1], 6.0);
  const BoardTorques down = board.torques(state_at(20.0, 0.0));
  EXPECT_DOUBLE_EQ(down[2][0], -26.0);
  EXPECT_DOUBLE_EQ(down[2][1], -6.0);
}

TEST(SpineBoardEmulator, DisabledLegGivesNoTorqueAndWimpAloneDoesNotEnable) {
  SpineBoardEmulator board;
  board.transfer(encode_command(pd_command(0, kFlagWimp)), state_at(0.0, 0.0));
  const BoardTorques tau = board.torques(state_at(-1.0, 0.0));
  for (const auto& kind : tau)
    for (double t : kind) EXPECT_EQ(t, 0.0);
}

TEST(SpineBoardEmulator, BadChecksumIsCountedAndThePreviousCommandHolds) {
  SpineBoardEmulator board;
  board.transfer(encode_command(pd_command(kFlagEnable, kFlagEnable)), state_at(0.0, 0.0));
  BoardCommand other = pd_command(kFlagEnable, kFlagEnable);
  other.tau_ff[0][0] = 5.0f;
  SpineBuffer corrupt = encode_command(other);
  corrupt[130] ^= 0xFF;
  board.transfer(corrupt, state_at(0.0, 0.0));
  EXPECT_EQ(board.frames(), 2u);
  EXPECT_EQ(board.checksum_errors(), 1u);
  EXPECT_EQ(board.command().tau_ff[0][0], 0.25f);
}

TEST(SpineBoardEmulator, ReplyCarriesTheStateAndEchoesTheFlags) {
  SpineBoardEmulator board;
  BoardJointState s;
  s.q[0] = {0.5, -0.5};
  s.q[2] = {4.0, -4.0};
  s.qd[1] = {1.25, -2.0};
  const SpineBuffer reply = board.transfer(encode_command(pd_command(kFlagEnable, 3)), s);
  const Decoded<BoardReply> decoded = decode_reply(reply);
  ASSERT_TRUE(decoded.valid());
  EXPECT_EQ(decoded.frame.q[0][0], 0.5f);
  EXPECT_EQ(decoded.frame.q[2][1], -4.0f);
  EXPECT_EQ(decoded.frame.qd[1][0], 1.25f);
  EXPECT_EQ(decoded.frame.qd[1][1], -2.0f);
  EXPECT_EQ(decoded.frame.flags[0], kFlagEnable);
  EXPECT_EQ(decoded.frame.flags[1], 3);
  for (std::size_t i = kReplyBytes; i < reply.size(); ++i) EXPECT_EQ(reply[i], 0);
}

}  // namespace
}  // namespace mato::hardware
