// The emulated robot end to end through the same code the gateway runs on the robot: SpineLink
// over the SPI sockets and the VN-100 reader on the pseudo-terminal, with the emulator served
// on a thread. Checked against the simulator's own state and against physics (a robot with its
// legs off falls; one holding its stance under PD stands).
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "mato/hardware/emulated_robot.hpp"
#include "mato/hardware/imu.hpp"
#include "mato/hardware/spine_link.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::hardware {
namespace {

const model::Robot& robot() {
  static const model::Robot r = model::load_robot(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
  return r;
}

class Bench {
 public:
  Bench() : emulated_(robot(), EmulatedRobotOptions{}) {
    link_ = std::make_unique<SpineLink>(
        std::make_unique<SocketSpiTransport>(emulated_.take_host_spi(), 50'000'000),
        SpineConversion(*robot().config.spine));
    imu_ = std::make_unique<Vn100Reader>(SerialPort(emulated_.imu_device(), 921600), ImuMounting{});
    // The counter's release / acquire orders the emulator's world updates before the test's
    // reads of them: between cycles the emulator waits in poll and touches nothing.
    server_ = std::thread([this] {
      while (!stop_)
        if (emulated_.serve(5'000'000)) served_.fetch_add(1, std::memory_order_release);
    });
  }
  ~Bench() {
    stop_ = true;
    server_.join();
  }
  // One gateway cycle; the emulator steps 2 ms once both boards have their frames.
  void cycle(const JointCommand& command) {
    ASSERT_TRUE(link_->exchange(command, 0.0)) << link_->transport().last_error();
    const std::uint64_t target = ++cycles_;
    while (served_.load(std::memory_order_acquire) < target) std::this_thread::yield();
  }
  SpineLink& link() { return *link_; }
  Vn100Reader& imu() { return *imu_; }
  const EmulatedRobot& emulated() const { return emulated_; }

 private:
  EmulatedRobot emulated_;
  std::unique_ptr<SpineLink> link_;
  std::unique_ptr<Vn100Reader> imu_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> served_{0};
  std::uint64_t cycles_ = 0;
  std::thread server_;
};

JointCommand stand_command() {
  JointCommand c;
  for (int j = 0; j < kNumJoints; ++j) {
    c.q_des[j] = robot().config.standing_joints[static_cast<std::size_t>(j)];
    c.kp[j] = robot().config.kp[static_cast<std::size_t>(j % 3)];
    c.kd[j] = robot().config.kd[static_cast<std::size_t>(j % 3)];
  }
  c.flags.fill(kFlagEnable);
  return c;
}

TEST(EmulatedRobot, LegsOffTheRobotFalls) {
  Bench bench;
  const double z0 = bench.emulated().world().state().q[2];
  for (int k = 0; k < 250; ++k) bench.cycle(JointCommand::disabled());
  EXPECT_LT(bench.emulated().world().state().q[2], z0 - 0.05);
  EXPECT_EQ(bench.emulated().world().state().tau, VecX::Zero(kNumJoints));
}

TEST(EmulatedRobot, StandsUnderPdAndReportsItsStateThroughTheWire) {
  Bench bench;
  const double z0 = bench.emulated().world().state().q[2];
  std::optional<ImuSample> imu;
  for (int k = 0; k < 500; ++k) {
    bench.cycle(stand_command());
    if (auto sample = bench.imu().poll()) imu = sample;
  }
  const sim::SimState& s = bench.emulated().world().state();
  EXPECT_NEAR(s.q[2], z0, 0.02) << "did not stand";
  // A board answers with the joint state it has when the frame arrives, before that cycle's
  // physics: the simulator's state now, through the spine conversion and float32.
  const VecX q_before = s.q.tail(kNumJoints), qd_before = s.v.tail(kNumJoints);
  bench.cycle(stand_command());
  EXPECT_LT((bench.link().measurement().q - q_before).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_LT((bench.link().measurement().qd - qd_before).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_EQ(bench.link().counters().checksum_errors, 0u);
  ASSERT_TRUE(imu.has_value()) << "no IMU packet arrived";
  EXPECT_EQ(bench.imu().counters().crc_errors, 0u);
  EXPECT_GT(bench.imu().counters().packets, 400u);
  // Standing still: the IMU reads about 1 g up in the base and a level orientation.
  EXPECT_NEAR(imu->linear_acceleration.z(), 9.81, 0.2);
  EXPECT_LT(imu->orientation.angularDistance(Quat::Identity()), 0.05);
}

}  // namespace
}  // namespace mato::hardware
