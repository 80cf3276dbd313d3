#pragma once
// Shared by the mato-sim system tests: the binary's arguments, its summary line, the robot, and
// the operator's side of mato/sim_control and mato/sim_status.
#include <csignal>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "mato/dds/dds.hpp"
#include "mato/model/urdf_loader.hpp"
#include "system_test_env.hpp"

namespace mato::test {

inline const std::string kSimDeploy = MATO_DEPLOY_DIR;
inline const std::string kSimMotion = kSimDeploy + "/motions/parkour.yaml";

// "mato-sim: steps=10 rejected=2 ..." -> {steps: 10, rejected: 2, ...}
inline std::map<std::string, std::string> sim_summary_of(const std::string& line) {
  std::map<std::string, std::string> out;
  std::istringstream in(line);
  for (std::string word; in >> word;) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) out[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return out;
}

// Stops the simulator (SIGINT) and returns its summary line's fields.
inline std::map<std::string, std::string> stop_sim(ChildProcess& sim) {
  sim.send_signal(SIGINT);
  const auto line = sim.read_line(10 * kSecond);
  EXPECT_TRUE(line.has_value()) << "no summary from mato-sim";
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
  return line ? sim_summary_of(*line) : std::map<std::string, std::string>{};
}

inline const model::Robot& sim_test_robot() {
  static const model::Robot robot = model::load_robot(kSimDeploy + "/robots/mini_cheetah.yaml");
  return robot;
}

inline motion::JointVector sim_standing_joints() {
  motion::JointVector j;
  for (int k = 0; k < kNumJoints; ++k)
    j[k] = sim_test_robot().config.standing_joints[static_cast<std::size_t>(k)];
  return j;
}

// The operator: requests on mato/sim_control, answers on mato/sim_status.
class SimOperator {
 public:
  explicit SimOperator(const dds::Participant& participant)
      : control_(participant, dds::topics::sim_control),
        status_(participant, dds::topics::sim_status,
                dds::topics::sim_status.qos.with_history_depth(64)) {}

  bool connect(Nanoseconds timeout) {
    return control_.wait_for_readers(1, timeout) && status_.wait_for_writers(1, timeout);
  }

  // Sends a request; returns its header.seq.
  std::uint64_t send(mato_msg_SimRequest request, std::uint32_t steps = 0,
                     mato_msg_SimSpawn spawn = mato_msg_SIM_SPAWN_CONFIGURED,
                     double drop_height = 0.0, Vec3 gravity = Vec3::Zero()) {
    mato_msg_SimControl msg{};
    msg.request = request;
    msg.steps = steps;
    msg.spawn = spawn;
    msg.drop_height = drop_height;
    for (int i = 0; i < 3; ++i) msg.gravity[i] = gravity[i];
    control_.publish(msg);
    return control_.last_seq();
  }

  // The first status (from now on, or the latest kept one) that satisfies `pred`.
  std::optional<mato_msg_SimStatus> wait(const std::function<bool(const mato_msg_SimStatus&)>& pred,
                                         Nanoseconds timeout) {
    const Nanoseconds deadline = monotonic_ns() + timeout;
    for (;;) {
      for (auto& received : status_.take_valid(32)) {
        latest_ = received.data.get();
        if (pred(*latest_)) return latest_;
      }
      const Nanoseconds left = deadline - monotonic_ns();
      if (left <= 0) return std::nullopt;
      status_.wait_for_data(std::min<Nanoseconds>(left, 50'000'000));
    }
  }
  // The status that answers request `seq`.
  std::optional<mato_msg_SimStatus> answer(std::uint64_t seq, Nanoseconds timeout = 10 * kSecond) {
    return wait([seq](const mato_msg_SimStatus& s) { return s.last_control_seq == seq; }, timeout);
  }
  const std::optional<mato_msg_SimStatus>& latest() const { return latest_; }

 private:
  dds::Writer<mato_msg_SimControl> control_;
  dds::Reader<mato_msg_SimStatus> status_;
  std::optional<mato_msg_SimStatus> latest_;
};

}  // namespace mato::test
