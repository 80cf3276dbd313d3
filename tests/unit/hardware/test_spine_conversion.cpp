// Model <-> spine conversions against the table of robots.md worked by hand, and the bytes a
// board receives for a known JointCommand.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mato/hardware/spine_conversion.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::hardware {
namespace {

constexpr double kPi = std::numbers::pi;

model::SpineConfig robots_md_table() {
  model::SpineConfig c;
  c.abad_sign = {-1, -1, 1, 1};
  c.abad_offset = {0, 0, 0, 0};
  c.hip_sign = {-1, 1, -1, 1};
  c.hip_offset = {kPi / 2, -kPi / 2, -kPi / 2, kPi / 2};
  c.knee_sign = {-0.6429, 0.6429, -0.6429, 0.6429};
  c.knee_offset = {4.35, -4.35, -4.35, 4.35};
  return c;
}

void put(SpineBuffer& buffer, std::size_t offset, std::array<std::uint8_t, 4> bytes) {
  for (std::size_t i = 0; i < 4; ++i) buffer[offset + i] = bytes[i];
}

TEST(SpineConversion, ShippedYamlHoldsTheRobotsMdTable) {
  const model::RobotConfig config =
      model::load_robot_config(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
  ASSERT_TRUE(config.spine.has_value());
  const model::SpineConfig expected = robots_md_table();
  EXPECT_EQ(config.spine->abad_sign, expected.abad_sign);
  EXPECT_EQ(config.spine->hip_sign, expected.hip_sign);
  EXPECT_EQ(config.spine->knee_sign, expected.knee_sign);
  EXPECT_EQ(config.spine->knee_offset, expected.knee_offset);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_DOUBLE_EQ(config.spine->hip_offset[i], expected.hip_offset[i]);
}

TEST(SpineConversion, CommandValuesByHand) {
  const SpineConversion conversion(robots_md_table());
  JointCommand command;
  // FR (leg 0, board 0 slot 0): sign -1 / -1 / -0.6429, offsets 0 / +pi/2 / +4.35.
  command.q_des.segment<3>(0) << 0.1, -0.8, 1.6;
  command.qd_des.segment<3>(0) << 1.0, 2.0, 2.0;
  command.kp.segment<3>(0) << 80, 80, 80;
  command.kd.segment<3>(0) << 2, 2, 2;
  command.tau_ff.segment<3>(0) << 3.0, -4.0, 10.0;
  // HL (leg 3, board 1 slot 1): sign +1 / +1 / +0.6429, offsets 0 / +pi/2 / +4.35.
  command.q_des.segment<3>(9) << -0.2, 0.5, 1.2;
  command.tau_ff.segment<3>(9) << 1.0, 1.0, 1.0;
  command.flags = {1, 0, 0, 3};

  const BoardCommand front = conversion.to_board(command, 0);
  EXPECT_FLOAT_EQ(front.q_des[0][0], -0.1f);
  EXPECT_FLOAT_EQ(front.q_des[1][0], static_cast<float>(0.8 + kPi / 2));         // 2.3707963
  EXPECT_FLOAT_EQ(front.q_des[2][0], static_cast<float>(1.6 / -0.6429 + 4.35));  // 1.8612770
  EXPECT_FLOAT_EQ(front.qd_des[0][0], -1.0f);
  EXPECT_FLOAT_EQ(front.qd_des[1][0], -2.0f);
  EXPECT_FLOAT_EQ(front.qd_des[2][0], static_cast<float>(2.0 / -0.6429));  // -3.1109037
  EXPECT_FLOAT_EQ(front.kp[0][0], 80.0f);
  EXPECT_FLOAT_EQ(front.kp[1][0], 80.0f);
  EXPECT_FLOAT_EQ(front.kp[2][0], 33.0656328f);  // 80 * 0.6429^2
  EXPECT_FLOAT_EQ(front.kd[2][0], 0.82664082f);  // 2 * 0.6429^2
  EXPECT_FLOAT_EQ(front.tau_ff[0][0], -3.0f);
  EXPECT_FLOAT_EQ(front.tau_ff[1][0], 4.0f);
  EXPECT_FLOAT_EQ(front.tau_ff[2][0], -6.429f);  // 10 * -0.6429
  EXPECT_EQ(front.flags[0], 1);
  EXPECT_EQ(front.flags[1], 0);
  // FL untouched joints sit at their offsets.
  EXPECT_FLOAT_EQ(front.q_des[1][1], static_cast<float>(-kPi / 2));
  EXPECT_FLOAT_EQ(front.q_des[2][1], -4.35f);

  const BoardCommand hind = conversion.to_board(command, 1);
  EXPECT_FLOAT_EQ(hind.q_des[0][1], -0.2f);
  EXPECT_FLOAT_EQ(hind.q_des[1][1], static_cast<float>(0.5 + kPi / 2));
  EXPECT_FLOAT_EQ(hind.q_des[2][1], static_cast<float>(1.2 / 0.6429 + 4.35));  // 6.2165422
  EXPECT_FLOAT_EQ(hind.tau_ff[2][1], 0.6429f);
  EXPECT_EQ(hind.flags[1], 3);
  EXPECT_FLOAT_EQ(hind.q_des[2][0], -4.35f);  // HR knee offset
}

TEST(SpineConversion, ZeroCommandPlusOneTorqueOnTheWire) {
  const SpineConversion conversion(robots_md_table());
  JointCommand command;
  command.tau_ff[1] = 1.0;  // FR hip: spine -1.0f
  command.flags = {1, 3, 0, 0};
  const SpineBuffer bytes = encode_command(conversion.to_board(command, 0));
  SpineBuffer expected{};
  put(expected, 8, {0x0F, 0xDB, 0x3F, 0xC9});    // q_des_hip[0]  = +pi/2 = 0x3FC90FDB
  put(expected, 12, {0x0F, 0xDB, 0xBF, 0xC9});   // q_des_hip[1]  = -pi/2 = 0xBFC90FDB
  put(expected, 16, {0x33, 0x33, 0x40, 0x8B});   // q_des_knee[0] = +4.35 = 0x408B3333
  put(expected, 20, {0x33, 0x33, 0xC0, 0x8B});   // q_des_knee[1] = -4.35 = 0xC08B3333
  put(expected, 104, {0x00, 0x00, 0xBF, 0x80});  // tau_hip_ff[0] = -1.0 = 0xBF800000 (word 26)
  put(expected, 120, {0x00, 0x01, 0x00, 0x00});  // flags[0] = 1
  put(expected, 124, {0x00, 0x03, 0x00, 0x00});  // flags[1] = 3
  // The four offsets cancel in pairs (they differ only in the sign bit, twice):
  // checksum = 0xBF800000 ^ 1 ^ 3 = 0xBF800002.
  put(expected, 128, {0x00, 0x02, 0xBF, 0x80});
  EXPECT_EQ(bytes, expected);
}

TEST(SpineConversion, ReplyValuesByHand) {
  const SpineConversion conversion(robots_md_table());
  BoardReply reply;
  // HR (board 1 slot 0): abad +1, hip -1 offset -pi/2, knee -0.6429 offset -4.35.
  reply.q[0][0] = 0.25f;
  reply.q[1][0] = static_cast<float>(-kPi / 2 - 0.7);  // hip q = (s - o) * -1 = 0.7
  reply.q[2][0] = -6.0f;                               // knee q = (-6 + 4.35) * -0.6429 = 1.060785
  reply.qd[0][0] = 1.5f;
  reply.qd[1][0] = -3.0f;  // hip qd = 3
  reply.qd[2][0] = 4.0f;   // knee qd = 4 * -0.6429 = -2.5716
  reply.flags = {1, 0};
  JointMeasurement m;
  m.q.setConstant(99.0);
  conversion.from_board(reply, 1, m);
  EXPECT_NEAR(m.q[6], 0.25, 1e-7);
  EXPECT_NEAR(m.q[7], 0.7, 1e-6);
  EXPECT_NEAR(m.q[8], 1.060785, 1e-6);
  EXPECT_NEAR(m.qd[6], 1.5, 1e-7);
  EXPECT_NEAR(m.qd[7], 3.0, 1e-7);
  EXPECT_NEAR(m.qd[8], -2.5716, 1e-6);
  EXPECT_EQ(m.flags[2], 1);
  // Board 0's legs are not touched.
  EXPECT_EQ(m.q[0], 99.0);
}

TEST(SpineConversion, MeasuredStateRoundTripsThroughTheSpine) {
  const SpineConversion conversion(robots_md_table());
  JointVector q, qd;
  for (int j = 0; j < kNumJoints; ++j) {
    q[j] = 0.1 * j - 0.5;
    qd[j] = 0.3 * j - 2.0;
  }
  JointMeasurement m;
  for (int board = 0; board < 2; ++board) {
    const BoardJointState spine = conversion.to_spine_state(q, qd, board);
    BoardReply reply;
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t s = 0; s < 2; ++s) {
        reply.q[k][s] = static_cast<float>(spine.q[k][s]);
        reply.qd[k][s] = static_cast<float>(spine.qd[k][s]);
      }
    conversion.from_board(reply, board, m);
  }
  // float32 on the wire: about 1e-6 relative.
  EXPECT_LT((m.q - q).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_LT((m.qd - qd).cwiseAbs().maxCoeff(), 2e-6);
}

TEST(SpineConversion, JointSideTorqueOfTheSpineLawMatchesTheCommand) {
  // The spine runs its PD law in its own units; converted back, the joint torque must be what
  // the command asks in model units: kp (q_des - q) + kd (qd_des - qd) + tau_ff. This holds
  // only with the gain scaling by 1 / ratio^2 (the knee).
  const SpineConversion conversion(robots_md_table());
  JointCommand command;
  JointVector q, qd;
  for (int j = 0; j < kNumJoints; ++j) {
    command.q_des[j] = 0.05 * j;
    command.qd_des[j] = -0.1 * j;
    command.kp[j] = 20.0 + j;
    command.kd[j] = 0.5 + 0.1 * j;
    command.tau_ff[j] = 0.3 * j - 1.0;
    q[j] = 0.04 * j + 0.02;
    qd[j] = 0.2 - 0.05 * j;
  }
  JointVector tau = JointVector::Zero();
  for (int board = 0; board < 2; ++board) {
    const BoardCommand frame = conversion.to_board(command, board);
    const BoardJointState s = conversion.to_spine_state(q, qd, board);
    std::array<std::array<double, 2>, 3> spine_tau{};
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < 2; ++i)
        spine_tau[k][i] = double{frame.kp[k][i]} * (double{frame.q_des[k][i]} - s.q[k][i]) +
                          double{frame.kd[k][i]} * (double{frame.qd_des[k][i]} - s.qd[k][i]) +
                          double{frame.tau_ff[k][i]};
    conversion.torques_from_spine(spine_tau, board, tau);
  }
  const JointVector expected = command.kp.cwiseProduct(command.q_des - q) +
                               command.kd.cwiseProduct(command.qd_des - qd) + command.tau_ff;
  EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-4);  // float32 rounding of the frame
}

TEST(SpineConversion, ZeroSignIsRefusedNamingTheEntry) {
  model::SpineConfig bad = robots_md_table();
  bad.knee_sign[2] = 0.0;
  try {
    SpineConversion conversion(bad);
    FAIL() << "accepted a zero sign";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("spine.knee_sign[2]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mato::hardware
