// A whole SPI cycle over the socket transport against emulated boards on the other end
// (a thread here, the emulated robot in the gateway): bytes, conversions, reply handling,
// checksum errors and a board that stops answering.
#include <atomic>
#include <functional>
#include <limits>
#include <thread>

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>

#include "mato/hardware/spine_board_emulator.hpp"
#include "mato/hardware/spine_link.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::hardware {
namespace {

model::SpineConfig shipped_spine() {
  return *model::load_robot_config(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml").spine;
}

// Serves both boards from a thread: replies with the spine image of a fixed joint state,
// optionally corrupting replies of one board or going silent.
class BoardServer {
 public:
  BoardServer(std::array<FileDescriptor, 2> fds, SpineConversion conversion, JointVector q,
              JointVector qd)
      : fds_(std::move(fds)), conversion_(conversion), q_(q), qd_(qd), thread_([this] { run(); }) {}
  ~BoardServer() {
    stop_ = true;
    thread_.join();
  }
  std::atomic<bool> corrupt_board1{false};
  std::atomic<bool> silent_board0{false};
  const SpineBoardEmulator& board(int b) const { return boards_[static_cast<std::size_t>(b)]; }

 private:
  void run() {
    while (!stop_) {
      pollfd p[2] = {{fds_[0].get(), POLLIN, 0}, {fds_[1].get(), POLLIN, 0}};
      if (::poll(p, 2, 5) <= 0) continue;
      for (int b = 0; b < 2; ++b) {
        if ((p[b].revents & POLLIN) == 0) continue;
        SpineBuffer rx{};
        if (::recv(fds_[static_cast<std::size_t>(b)].get(), rx.data(), rx.size(), 0) !=
            static_cast<ssize_t>(rx.size()))
          continue;
        SpineBuffer reply = boards_[static_cast<std::size_t>(b)].transfer(
            rx, conversion_.to_spine_state(q_, qd_, b));
        if (b == 0 && silent_board0) continue;
        if (b == 1 && corrupt_board1) reply[7] ^= 0x40;
        ::send(fds_[static_cast<std::size_t>(b)].get(), reply.data(), reply.size(), MSG_NOSIGNAL);
      }
    }
  }

  std::array<FileDescriptor, 2> fds_;
  SpineConversion conversion_;
  JointVector q_, qd_;
  std::array<SpineBoardEmulator, 2> boards_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Rig {
  Rig() : conversion(shipped_spine()) {
    for (int j = 0; j < kNumJoints; ++j) {
      q[j] = 0.05 * j - 0.3;
      qd[j] = 0.5 - 0.1 * j;
    }
    FileDescriptorPair b0 = make_seqpacket_pair();
    FileDescriptorPair b1 = make_seqpacket_pair();
    std::array<FileDescriptor, 2> host{std::move(b0.first), std::move(b1.first)};
    std::array<FileDescriptor, 2> boards{std::move(b0.second), std::move(b1.second)};
    server = std::make_unique<BoardServer>(std::move(boards), conversion, q, qd);
    link = std::make_unique<SpineLink>(
        std::make_unique<SocketSpiTransport>(std::move(host), 20'000'000), conversion);
  }
  SpineConversion conversion;
  JointVector q, qd;
  std::unique_ptr<BoardServer> server;
  std::unique_ptr<SpineLink> link;
};

TEST(SpineLink, CycleDeliversTheCommandAndReturnsTheMeasuredState) {
  Rig rig;
  EXPECT_GT(rig.link->missed_in_a_row(), 0u);  // no reply yet
  JointCommand command;
  command.q_des.setConstant(0.2);
  command.kp.setConstant(10.0);
  command.flags = {1, 1, 3, 0};
  EXPECT_TRUE(rig.link->exchange(command, 1.0));
  EXPECT_LT((rig.link->measurement().q - rig.q).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_LT((rig.link->measurement().qd - rig.qd).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_EQ(rig.link->measurement().flags, command.flags);  // the boards echo the flags
  EXPECT_EQ(rig.link->last_reply(0), 1.0);
  EXPECT_EQ(rig.link->measurement_age(1.5), 0.5);
  // The board got exactly the bytes of the codec.
  EXPECT_EQ(encode_command(rig.server->board(1).command()), rig.link->last_sent(1));
  EXPECT_EQ(rig.server->board(1).command().flags[0], 3);
  EXPECT_EQ(rig.link->counters().checksum_errors, 0u);
  EXPECT_EQ(rig.link->missed_in_a_row(), 0u);
}

TEST(SpineLink, BadReplyChecksumIsCountedAndTheReplyDiscarded) {
  Rig rig;
  rig.link->exchange(JointCommand{}, 1.0);
  rig.server->corrupt_board1 = true;
  EXPECT_FALSE(rig.link->exchange(JointCommand{}, 2.0));
  EXPECT_EQ(rig.link->counters().checksum_errors, 1u);
  EXPECT_EQ(rig.link->last_reply(0), 2.0);
  EXPECT_EQ(rig.link->last_reply(1), 1.0);  // board 1 kept its last good reply
  EXPECT_EQ(rig.link->measurement_age(2.0), 1.0);
  EXPECT_EQ(rig.link->missed_in_a_row(), 1u);
  EXPECT_FALSE(rig.link->exchange(JointCommand{}, 3.0));
  EXPECT_EQ(rig.link->missed_in_a_row(), 2u);
  rig.server->corrupt_board1 = false;
  EXPECT_TRUE(rig.link->exchange(JointCommand{}, 4.0));
  EXPECT_EQ(rig.link->missed_in_a_row(), 0u);
}

TEST(SpineLink, SilentBoardIsATransferErrorAndALateReplyIsNotTakenForTheNext) {
  Rig rig;
  rig.server->silent_board0 = true;
  EXPECT_FALSE(rig.link->exchange(JointCommand{}, 1.0));
  EXPECT_EQ(rig.link->counters().transfer_errors, 1u);
  EXPECT_NE(rig.link->transport().last_error().find("no reply"), std::string::npos);
  rig.server->silent_board0 = false;
  EXPECT_TRUE(rig.link->exchange(JointCommand{}, 2.0));
  EXPECT_EQ(rig.link->counters().transfer_errors, 1u);
}

// A transport in this thread: each board replies with `reply[board]` (a function of the
// exchange count), so a test can play stuck or frozen boards byte for byte.
class ScriptedTransport : public SpiTransport {
 public:
  std::array<std::function<SpineBuffer(int)>, kSpineBoards> reply;
  bool transfer(int board, const SpineBuffer&, SpineBuffer& rx) override {
    rx = reply[static_cast<std::size_t>(board)](count_[static_cast<std::size_t>(board)]++);
    return true;
  }
  const std::string& last_error() const override { return error_; }
  std::string describe() const override { return "scripted"; }

 private:
  std::array<int, kSpineBoards> count_{};
  std::string error_;
};

struct ScriptedRig {
  ScriptedRig() : conversion(shipped_spine()) {
    auto owned = std::make_unique<ScriptedTransport>();
    transport = owned.get();
    // A live board: a joint state that moves a little every exchange.
    for (int board = 0; board < kSpineBoards; ++board) {
      transport->reply[static_cast<std::size_t>(board)] = [this, board](int n) {
        return live(board, n);
      };
    }
    const model::RobotConfig robot =
        model::load_robot_config(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
    link =
        std::make_unique<SpineLink>(std::move(owned), conversion, ReplyBounds::from_robot(robot));
  }
  SpineBuffer live(int board, int n) const {
    JointVector q = JointVector::Constant(0.3), qd = JointVector::Constant(1e-3 * n);
    BoardJointState s = conversion.to_spine_state(q, qd, board);
    BoardReply reply;
    for (int k = 0; k < 3; ++k)
      for (int slot = 0; slot < kLegsPerBoard; ++slot) {
        reply.q[k][slot] = static_cast<float>(s.q[k][slot]);
        reply.qd[k][slot] = static_cast<float>(s.qd[k][slot]);
      }
    return encode_reply(reply);
  }
  // A command that differs every call.
  JointCommand next_command() {
    JointCommand c;
    c.tau_ff.setConstant(0.01 * ++commands);
    return c;
  }
  SpineConversion conversion;
  ScriptedTransport* transport = nullptr;
  std::unique_ptr<SpineLink> link;
  int commands = 0;
};

TEST(SpineLink, AllZeroReplyPassesTheChecksumButIsCountedAndDiscarded) {
  ScriptedRig rig;
  ASSERT_TRUE(rig.link->exchange(rig.next_command(), 1.0));
  const SpineBuffer zero{};
  ASSERT_TRUE(decode_reply(zero).valid())
      << "the XOR of zeros is zero: the checksum cannot see MISO stuck low";
  rig.transport->reply[1] = [&](int) { return zero; };
  const JointMeasurement before = rig.link->measurement();
  EXPECT_FALSE(rig.link->exchange(rig.next_command(), 2.0));
  EXPECT_EQ(rig.link->counters().zero_replies, 1u);
  EXPECT_EQ(rig.link->counters().checksum_errors, 0u);
  EXPECT_EQ(rig.link->last_reply(1), 1.0) << "board 1 kept its last good reply";
  EXPECT_EQ(rig.link->measurement().q, before.q);
  for (int k = 0; k < 5; ++k) rig.link->exchange(rig.next_command(), 3.0 + k);
  EXPECT_EQ(rig.link->missed_in_a_row(), 6u)
      << "counts towards the missed replies that end in damping";
}

TEST(SpineLink, ReplyFrozenWhileTheCommandsChangeIsAFault) {
  ScriptedRig rig;
  const SpineBuffer frozen = rig.live(0, 7);
  rig.transport->reply[0] = [&](int) { return frozen; };
  // Identical replies under changing commands: taken until kFrozenReplyCycles in a row.
  for (int n = 0; n < kFrozenReplyCycles; ++n)
    ASSERT_TRUE(rig.link->exchange(rig.next_command(), n)) << n;
  EXPECT_FALSE(rig.link->exchange(rig.next_command(), 100.0));
  EXPECT_EQ(rig.link->counters().frozen_replies, 1u);
  EXPECT_EQ(rig.link->missed_in_a_row(), 1u);
  // The same reply while the command does not change is no evidence either way.
  ScriptedRig still;
  still.transport->reply[0] = [&](int) { return frozen; };
  for (int n = 0; n < 3 * kFrozenReplyCycles; ++n)
    ASSERT_TRUE(still.link->exchange(JointCommand{}, n)) << n;
  EXPECT_EQ(still.link->counters().frozen_replies, 0u);
  // A reply that changes again is taken at once.
  rig.transport->reply[0] = [&](int n) { return rig.live(0, n); };
  EXPECT_TRUE(rig.link->exchange(rig.next_command(), 101.0));
}

TEST(SpineLink, MeasuredJointOutsideTheLimitsPlusMarginIsAFault) {
  ScriptedRig rig;
  const model::RobotConfig robot =
      model::load_robot_config(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
  const ReplyBounds bounds = ReplyBounds::from_robot(robot);
  EXPECT_GT(bounds.q_upper[2], robot.joint_limits[2].upper)
      << "a margin beyond the operating limit";
  auto reply_with = [&](int joint, double q, double qd) {
    JointVector qs = JointVector::Constant(0.3), qds = JointVector::Zero();
    qs[joint] = q;
    qds[joint] = qd;
    BoardJointState s = rig.conversion.to_spine_state(qs, qds, 1);
    BoardReply reply;
    for (int k = 0; k < 3; ++k)
      for (int slot = 0; slot < kLegsPerBoard; ++slot) {
        reply.q[k][slot] = static_cast<float>(s.q[k][slot]);
        reply.qd[k][slot] = static_cast<float>(s.qd[k][slot]);
      }
    return encode_reply(reply);
  };
  const int knee = joint_index(3, 2);  // board 1
  rig.transport->reply[1] = [&](int) { return reply_with(knee, bounds.q_upper[knee] + 0.01, 0.0); };
  EXPECT_FALSE(rig.link->exchange(rig.next_command(), 1.0));
  EXPECT_EQ(rig.link->counters().out_of_range_replies, 1u);
  rig.transport->reply[1] = [&](int) { return reply_with(knee, bounds.q_lower[knee] - 0.01, 0.0); };
  EXPECT_FALSE(rig.link->exchange(rig.next_command(), 2.0));
  rig.transport->reply[1] = [&](int) { return reply_with(knee, 1.0, -1.01 * bounds.qd_max[knee]); };
  EXPECT_FALSE(rig.link->exchange(rig.next_command(), 3.0));
  EXPECT_EQ(rig.link->counters().out_of_range_replies, 3u);
  EXPECT_EQ(rig.link->last_reply(1), -std::numeric_limits<double>::infinity());
  // Inside the margin (on the hard stop beyond the operating limit): a true measurement.
  rig.transport->reply[1] = [&](int) {
    return reply_with(knee, robot.joint_limits[2].upper + 0.1, 0.0);
  };
  EXPECT_TRUE(rig.link->exchange(rig.next_command(), 4.0));
  EXPECT_NEAR(rig.link->measurement().q[knee], robot.joint_limits[2].upper + 0.1, 1e-5);
}

}  // namespace
}  // namespace mato::hardware
