// A whole SPI cycle over the socket transport against emulated boards on the other end
// (a thread here, the emulated robot in the gateway): bytes, conversions, reply handling,
// checksum errors and a board that stops answering.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <poll.h>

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
  BoardServer(std::array<FileDescriptor, 2> fds, SpineConversion conversion, JointVector q, JointVector qd)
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
        if (::recv(fds_[static_cast<std::size_t>(b)].get(), rx.data(), rx.size(), 0) != static_cast<ssize_t>(rx.size()))
          continue;
        SpineBuffer reply = boards_[static_cast<std::size_t>(b)].transfer(rx, conversion_.to_spine_state(q_, qd_, b));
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
    link = std::make_unique<SpineLink>(std::make_unique<SocketSpiTransport>(std::move(host), 20'000'000), conversion);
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

}  // namespace
}  // namespace mato::hardware
