#include "mato/hardware/emulated_robot.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "mato/core/error.hpp"
#include "mato/model/configuration.hpp"

namespace mato::hardware {
namespace {

// A pseudo-terminal in raw mode (no echo, no line editing) with the slave kept open, so the
// master never sees a hang-up while the gateway opens and closes its side.
void open_pty(FileDescriptor& master, FileDescriptor& slave, std::string& slave_path) {
  master = FileDescriptor(posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  ensure(master.valid(), "emulated IMU: posix_openpt: {}", std::strerror(errno));
  ensure(grantpt(master.get()) == 0 && unlockpt(master.get()) == 0,
         "emulated IMU: grantpt/unlockpt: {}", std::strerror(errno));
  char name[128] = {};
  ensure(ptsname_r(master.get(), name, sizeof(name)) == 0, "emulated IMU: ptsname: {}",
         std::strerror(errno));
  slave_path = name;
  slave = FileDescriptor(::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  ensure(slave.valid(), "emulated IMU: cannot open {}: {}", slave_path, std::strerror(errno));
  termios tio{};
  ensure(tcgetattr(slave.get(), &tio) == 0, "emulated IMU: tcgetattr: {}", std::strerror(errno));
  cfmakeraw(&tio);
  ensure(tcsetattr(slave.get(), TCSANOW, &tio) == 0, "emulated IMU: tcsetattr: {}",
         std::strerror(errno));
}

VecX spawn_configuration(const model::Robot& robot, double height) {
  VecX q = model::neutral(robot.model);
  q[2] = robot.config.standing_base_height + height;
  for (int j = 0; j < kNumJoints; ++j)
    q[7 + j] = robot.config.standing_joints[static_cast<std::size_t>(j)];
  return q;
}

}  // namespace

EmulatedRobot::EmulatedRobot(const model::Robot& robot, EmulatedRobotOptions options)
    : conversion_([&] {
        ensure(robot.config.spine.has_value(), "robot '{}' has no spine table in its YAML",
               robot.config.robot);
        return SpineConversion(*robot.config.spine);
      }()),
      options_(std::move(options)), world_(robot, options_.terrain, options_.sim) {
  const SpineBoardLimits limits = spine_board_limits(robot.config, options_.wimp_torque);
  boards_ = {SpineBoardEmulator(limits), SpineBoardEmulator(limits)};
  for (std::size_t b = 0; b < board_ends_.size(); ++b) {
    FileDescriptorPair pair = make_seqpacket_pair();
    host_ends_[b] = std::move(pair.first);
    board_ends_[b] = std::move(pair.second);
  }
  open_pty(pty_master_, pty_slave_, imu_device_);
  steps_per_cycle_ = static_cast<int>(std::lround(options_.cycle / world_.time_step()));
  ensure(steps_per_cycle_ >= 1 &&
             std::abs(steps_per_cycle_ * world_.time_step() - options_.cycle) < 1e-9,
         "emulated robot: cycle {} s is not a whole number of simulator steps of {} s",
         options_.cycle, world_.time_step());
  world_.set_state(spawn_configuration(robot, options_.spawn_height), VecX::Zero(robot.model.nv));
  world_.set_motor_mode(sim::MotorMode::Command);
  world_.set_command(sim::JointCommand::zero(kNumJoints));
}

std::array<FileDescriptor, kSpineBoards> EmulatedRobot::take_host_spi() {
  ensure(host_ends_[0].valid(), "emulated robot: the SPI host ends were already taken");
  return std::move(host_ends_);
}

bool EmulatedRobot::serve(Nanoseconds timeout) {
  pollfd fds[kSpineBoards] = {{board_ends_[0].get(), POLLIN, 0}, {board_ends_[1].get(), POLLIN, 0}};
  const int ready = ::poll(fds, kSpineBoards, static_cast<int>(timeout / 1'000'000));
  if (ready <= 0) return false;
  for (int b = 0; b < kSpineBoards; ++b)
    if ((fds[b].revents & POLLIN) != 0) handle_transfer(b);
  if (!commanded_[0] || !commanded_[1]) return false;
  commanded_.fill(false);
  step_cycle();
  write_imu();
  ++cycles_;
  return true;
}

void EmulatedRobot::handle_transfer(int board) {
  const auto b = static_cast<std::size_t>(board);
  SpineBuffer rx{};
  const ssize_t n = ::recv(board_ends_[b].get(), rx.data(), rx.size(), MSG_DONTWAIT);
  if (n != static_cast<ssize_t>(rx.size())) return;  // a short or failed read is no transfer
  const sim::SimState& s = world_.state();
  const JointVector q = s.q.tail<kNumJoints>();
  const JointVector qd = s.v.tail<kNumJoints>();
  const SpineBuffer reply = boards_[b].transfer(rx, conversion_.to_spine_state(q, qd, board));
  ::send(board_ends_[b].get(), reply.data(), reply.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  commanded_[b] = true;
}

void EmulatedRobot::step_cycle() {
  sim::JointCommand drive = sim::JointCommand::zero(kNumJoints);  // kp = kd = 0: torque only
  for (int step = 0; step < steps_per_cycle_; ++step) {
    const sim::SimState& s = world_.state();
    const JointVector q = s.q.tail<kNumJoints>();
    const JointVector qd = s.v.tail<kNumJoints>();
    JointVector tau = JointVector::Zero();
    for (int b = 0; b < kSpineBoards; ++b)
      conversion_.torques_from_spine(
          boards_[static_cast<std::size_t>(b)].torques(conversion_.to_spine_state(q, qd, b)), b,
          tau);
    drive.tau_ff = tau;
    world_.set_command(drive);
    world_.step();
  }
}

void EmulatedRobot::write_imu() {
  const sim::ImuReading& r = world_.state().imu;
  ImuSample base;
  base.orientation = r.orientation;
  base.angular_velocity = r.angular_velocity;
  base.linear_acceleration = r.linear_acceleration;
  const auto packet = encode_vn100(to_sensor(base, options_.imu_mounting));
  // A serial line has no back-pressure: if nobody reads, packets are lost, as on the robot.
  if (::write(pty_master_.get(), packet.data(), packet.size()) !=
      static_cast<ssize_t>(packet.size()))
    ++imu_dropped_;
}

}  // namespace mato::hardware
