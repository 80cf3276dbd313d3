// mato-gateway's per-cycle computation, piece by piece (docs/gateway.md): the spine codec
// (command encode, reply decode, the XOR checksum), the model <-> spine conversions, the
// VN-100 parser, the safety layer, and the state estimator's update. Each iteration times a
// small batch of calls with the steady clock and records the time per call, so besides Google
// Benchmark's mean the counters give the median (p50_ns) and the 99th percentile (p99_ns) of
// single cycles: the tail is what a 500 Hz loop has to budget for.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "mato/estimation/state_estimator.hpp"
#include "mato/hardware/safety.hpp"
#include "mato/hardware/spine_board_emulator.hpp"
#include "mato/hardware/spine_conversion.hpp"
#include "mato/hardware/spine_frame.hpp"
#include "mato/hardware/vn100.hpp"
#include "mato/model/urdf_loader.hpp"

namespace {

using namespace mato;
using namespace mato::hardware;

const model::Robot& mini_cheetah() {
  static const model::Robot robot = model::load_robot(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
  return robot;
}

const SpineConversion& conversion() {
  static const SpineConversion c(*mini_cheetah().config.spine);
  return c;
}

JointVector standing_joints() {
  JointVector q;
  for (int j = 0; j < kNumJoints; ++j)
    q[j] = mini_cheetah().config.standing_joints[static_cast<std::size_t>(j)];
  return q;
}

// A standing command with a little of everything (rates, feed-forward), every leg enabled.
JointCommand standing_command() {
  JointCommand c;
  c.q_des = standing_joints();
  for (int j = 0; j < kNumJoints; ++j) {
    c.qd_des[j] = 0.01 * (j - 6);
    c.kp[j] = mini_cheetah().config.kp[static_cast<std::size_t>(j % 3)];
    c.kd[j] = mini_cheetah().config.kd[static_cast<std::size_t>(j % 3)];
    c.tau_ff[j] = 0.1 * (j % 3) - 0.05;
  }
  c.flags.fill(kFlagEnable);
  return c;
}

// Runs `call` in batches of `batch` per iteration; counters: median and p99 per call (ns).
template <typename Call> void per_call(benchmark::State& state, int batch, Call&& call) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> ns;
  ns.reserve(1 << 20);
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    for (int i = 0; i < batch; ++i) call();
    const Clock::time_point t1 = Clock::now();
    if (ns.size() < ns.capacity())
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / batch);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * batch);
  if (ns.empty()) return;
  const auto at = [&](double fraction) {
    const auto k = static_cast<std::ptrdiff_t>(fraction * static_cast<double>(ns.size() - 1));
    std::nth_element(ns.begin(), ns.begin() + k, ns.end());
    return ns[static_cast<std::size_t>(k)];
  };
  state.counters["p50_ns"] = at(0.50);
  state.counters["p99_ns"] = at(0.99);
}

void BM_EncodeCommandBothBoards(benchmark::State& state) {
  const JointCommand command = standing_command();
  const BoardCommand boards[2] = {conversion().to_board(command, 0),
                                  conversion().to_board(command, 1)};
  per_call(state, 8, [&] {
    for (const BoardCommand& b : boards) {
      SpineBuffer wire = encode_command(b);
      benchmark::DoNotOptimize(wire.data());
    }
  });
}

void BM_DecodeReplyBothBoards(benchmark::State& state) {
  const JointVector q = standing_joints();
  JointVector qd = JointVector::LinSpaced(-0.3, 0.3);
  SpineBuffer wire[2];
  for (int board = 0; board < kSpineBoards; ++board) {
    const BoardJointState s = conversion().to_spine_state(q, qd, board);
    BoardReply reply;
    for (int kind = 0; kind < 3; ++kind)
      for (int slot = 0; slot < kLegsPerBoard; ++slot) {
        reply.q[kind][slot] = static_cast<float>(s.q[kind][slot]);
        reply.qd[kind][slot] = static_cast<float>(s.qd[kind][slot]);
      }
    reply.flags.fill(kFlagEnable);
    wire[board] = encode_reply(reply);
  }
  per_call(state, 8, [&] {
    for (const SpineBuffer& w : wire) {
      Decoded<BoardReply> reply = decode_reply(w);
      benchmark::DoNotOptimize(reply);
    }
  });
}

void BM_XorChecksumCommand(benchmark::State& state) {
  const SpineBuffer wire = encode_command(conversion().to_board(standing_command(), 0));
  per_call(state, 64, [&] {
    std::uint32_t sum = xor_checksum(wire, kCommandWords - 1);
    benchmark::DoNotOptimize(sum);
  });
}

// Model units -> both boards' frames (sign, offset, knee ratio, gain scaling, float32).
void BM_ConvertCommandToBoards(benchmark::State& state) {
  const JointCommand command = standing_command();
  per_call(state, 8, [&] {
    for (int board = 0; board < kSpineBoards; ++board) {
      BoardCommand b = conversion().to_board(command, board);
      benchmark::DoNotOptimize(b);
    }
  });
}

// Both replies -> model joints, and the spine's law at that state back to joint torques (what
// the gateway publishes as effort).
void BM_ConvertRepliesAndTorques(benchmark::State& state) {
  const JointCommand command = standing_command();
  const SpineBoardLimits limits = spine_board_limits(mini_cheetah().config);
  BoardReply replies[2];
  for (int board = 0; board < kSpineBoards; ++board) {
    const BoardJointState s =
        conversion().to_spine_state(standing_joints(), JointVector::Zero(), board);
    for (int kind = 0; kind < 3; ++kind)
      for (int slot = 0; slot < kLegsPerBoard; ++slot)
        replies[board].q[kind][slot] = static_cast<float>(s.q[kind][slot]);
  }
  JointMeasurement m;
  JointVector tau;
  per_call(state, 4, [&] {
    for (int board = 0; board < kSpineBoards; ++board)
      conversion().from_board(replies[board], board, m);
    for (int board = 0; board < kSpineBoards; ++board) {
      const BoardTorques spine =
          board_torques(conversion().to_board(command, board),
                        conversion().to_spine_state(m.q, m.qd, board), limits);
      conversion().torques_from_spine(spine, board, tau);
    }
    benchmark::DoNotOptimize(tau.data());
  });
}

void BM_Vn100ParsePacket(benchmark::State& state) {
  Vn100Sample sample;
  sample.orientation = Quat(Eigen::AngleAxisd(0.1, Vec3(1, 2, 3).normalized()));
  sample.angular_rate = Vec3(0.1, -0.2, 0.3);
  sample.acceleration = Vec3(0.2, 0.1, -9.8);
  const auto packet = encode_vn100(sample);
  Vn100Parser parser;
  per_call(state, 8, [&] {
    parser.feed(packet);
    std::optional<Vn100Sample> s = parser.take();
    benchmark::DoNotOptimize(s);
  });
}

// One cycle of the safety layer: a command offered and the cycle's update (soft start over).
void BM_SafetyOfferAndUpdate(benchmark::State& state) {
  SafetyLayer safety(SafetyConfig::from_robot(mini_cheetah().config));
  safety.arm();
  const JointCommand command = standing_command();
  SafetyState measured;
  measured.q = standing_joints();
  measured.joints_valid = true;
  measured.orientation_valid = true;
  double now = 0.0;
  for (int k = 0; k < 1000; ++k, now += 0.002) {  // past the soft start
    safety.offer(command, now);
    safety.update(now, measured);
  }
  per_call(state, 4, [&] {
    safety.offer(command, now);
    SafetyOutput out = safety.update(now, measured);
    benchmark::DoNotOptimize(out);
    now += 0.002;
  });
}

// The estimator's update on a standing robot (kinematics, contacts from torques, the 18-state
// Kalman filter with four feet in stance).
void BM_EstimatorUpdateStanding(benchmark::State& state) {
  estimation::StateEstimator estimator(mini_cheetah(), estimation::EstimatorConfig{});
  const JointVector q = standing_joints();
  // Joint torques that load every leg (hip and knee against the weight).
  JointVector tau;
  for (int leg = 0; leg < kNumLegs; ++leg) tau.segment<3>(3 * leg) = Vec3(0.0, -1.5, 4.5);
  estimation::ImuReading imu;
  imu.linear_acceleration = Vec3(0.0, 0.0, 9.81);
  for (int k = 0; k < 100; ++k) estimator.update(q, JointVector::Zero(), tau, imu, 0.002);
  JointVector qd = JointVector::Zero();
  int k = 0;
  per_call(state, 1, [&] {
    qd[k % kNumJoints] = 1e-3 * (k % 7);  // vary the input a little
    ++k;
    const estimation::BaseEstimate& e = estimator.update(q, qd, tau, imu, 0.002);
    benchmark::DoNotOptimize(e.position.data());
  });
}

// Median and spread over 5 repetitions of each (the p50_ns / p99_ns counters are within one).
#define MATO_HW_BENCH(name) \
  BENCHMARK(name)->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.2)
MATO_HW_BENCH(BM_EncodeCommandBothBoards);
MATO_HW_BENCH(BM_DecodeReplyBothBoards);
MATO_HW_BENCH(BM_XorChecksumCommand);
MATO_HW_BENCH(BM_ConvertCommandToBoards);
MATO_HW_BENCH(BM_ConvertRepliesAndTorques);
MATO_HW_BENCH(BM_Vn100ParsePacket);
MATO_HW_BENCH(BM_SafetyOfferAndUpdate);
MATO_HW_BENCH(BM_EstimatorUpdateStanding);

}  // namespace
