#pragma once
// The controller's side of mato-sim's lock-step protocol, for system tests and benchmarks:
// read a state (reliably), answer it with one JointCommand, repeat. States re-sent by the
// simulator carry the same header.seq and are answered only once.
#include <cstdint>
#include <optional>

#include "mato/dds/convert_robot.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/writer.hpp"

namespace mato::test {

class LockstepClient {
 public:
  explicit LockstepClient(const dds::Participant& participant)
      : states_(participant, dds::topics::robot_state, dds::profiles::command),
        commands_(participant, dds::topics::joint_command) {}

  // Both directions matched with the simulator.
  bool connect(Nanoseconds timeout) {
    return states_.wait_for_writers(1, timeout) && commands_.wait_for_readers(1, timeout);
  }

  // The next state not seen before; nullopt on timeout.
  std::optional<dds::RobotStateData> next_state(Nanoseconds timeout) {
    const Nanoseconds deadline = monotonic_ns() + timeout;
    for (;;) {
      for (auto& sample : states_.take_valid(8)) {
        if (sample.data->header.seq <= last_seq_) continue;  // a re-sent state
        last_seq_ = sample.data->header.seq;
        pending_.push_back(dds::from_msg(sample.data.get()));
      }
      if (!pending_.empty()) {
        dds::RobotStateData state = pending_.front();
        pending_.erase(pending_.begin());
        return state;
      }
      const Nanoseconds left = deadline - monotonic_ns();
      if (left <= 0) return std::nullopt;
      states_.wait_for_data(left);
    }
  }

  void send(const dds::JointCommandData& command) {
    mato_msg_JointCommand msg = dds::to_msg(command);
    commands_.publish(msg);
  }
  // A raw sample as is (to send malformed commands).
  void send_raw(mato_msg_JointCommand msg) { commands_.publish(msg); }

 private:
  dds::Reader<mato_msg_RobotState> states_;
  dds::Writer<mato_msg_JointCommand> commands_;
  std::uint64_t last_seq_ = 0;
  std::vector<dds::RobotStateData> pending_;
};

// The trivial controller: hold `joints` with gains kp, kd, every leg enabled, plus a small
// feed-forward that depends on the state (so that a closed loop is exercised).
inline dds::JointCommandData hold_command(const dds::RobotStateData& state,
                                          const motion::JointVector& joints, double kp, double kd,
                                          double tick) {
  dds::JointCommandData c;
  c.q_des = joints;
  for (int j = 0; j < kNumJoints; ++j) c.q_des[j] += 0.1 * std::sin(0.05 * tick + j);
  c.kp.setConstant(kp);
  c.kd.setConstant(kd);
  c.tau_ff = -0.05 * state.v.tail<kNumJoints>();
  c.leg_mode.fill(LegMode::Enabled);
  return c;
}

}  // namespace mato::test
