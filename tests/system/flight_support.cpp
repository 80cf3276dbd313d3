#include "flight_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "child_process.hpp"
#include "mato/consensus/plan.hpp"
#include "mato/core/error.hpp"
#include "mato/dds/dds.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/ocp/executor.hpp"
#include "mato/report/flight_metrics.hpp"
#include "sim_arming.hpp"

namespace mato::test::flight {

namespace {

constexpr Nanoseconds kSecond = 1'000'000'000;

std::string mpc_config(const FlightOptions& o) {
  const std::string path = output_path(o.tag + "_mpc.yaml");
  std::ofstream out(path);
  out << "robot: " << kDeploy << "/robots/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, clock: lockstep, fifo_priority: 0, lock_memory: false}\n"
      << "start_checks: {health: sim}\n"  // the sim role: mato-sim's status is the health
      << "status_rate_hz: 20\n"
      // Touchdowns from the knee-impact detector alone, as on the Mini Cheetah (no foot sensors):
      // never the simulator's contact flags.
      << "contact_sensing: none\n"
      << "base_state: " << o.base_state << "\n";
  if (o.gravity)
    out << "gravity: [" << o.gravity->x() << ", " << o.gravity->y() << ", " << o.gravity->z()
        << "]\n";
  out << "control:\n"
      << "  controller: " << o.controller << "\n"
      << "  supervisor: {ramp_time: 0.5, settle_time: 0.3"
      << (o.flying_start ? ", flying_start: true" : "") << "}\n"  // after the plan: the MPC's stand
      << o.extra_control_yaml;
  return path;
}

}  // namespace

const model::Robot& mini_cheetah() {
  static const model::Robot robot = model::load_robot(kDeploy + "/robots/mini_cheetah.yaml");
  return robot;
}

motion::MotionSpec motion_spec(const std::string& motion) {
  return motion::load_motion_spec(kDeploy + "/motions/" + motion + ".yaml", kDeploy + "/robots");
}

std::string output_path(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(MATO_BINARY_DIR) / "flight";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

const OfflinePlan* offline_plan(const std::string& motion) {
  return offline_plan(motion, motion_spec(motion));
}

const OfflinePlan* offline_plan(const std::string& motion, const motion::MotionSpec& spec) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<OfflinePlan>> cache;
  std::lock_guard lock(mutex);
  if (auto it = cache.find(motion); it != cache.end()) return it->second.get();
  consensus::ConsensusOptions options;
  options.policy = consensus::ConsensusPolicy::from_spec(spec);
  ocp::ThreadPool pool(2);
  const consensus::PlanResult result =
      consensus::plan(mini_cheetah(), spec, options, {}, nullptr, &pool);
  const motion::ConsensusResiduals res = result.final_residuals();
  std::ostringstream summary;
  summary << motion << ": planner " << consensus::to_string(result.status) << " after "
          << result.iterations.size() << " iterations, CEN " << result.cen_seconds() << " s, WBD "
          << result.wbd_seconds() << " s, residuals CoM " << res.com << " m, EE " << res.ee
          << " m, AM " << res.am << (result.reason.empty() ? "" : "; ") << result.reason;
  std::printf("%s\n", summary.str().c_str());
  if (!result.done()) {
    ADD_FAILURE() << summary.str();
    cache[motion] = nullptr;
    return nullptr;
  }
  auto plan = std::make_unique<OfflinePlan>();
  plan->trajectory = result.trajectory;
  plan->summary = summary.str();
  return (cache[motion] = std::move(plan)).get();
}

FlightRun fly(const motion::Trajectory& plan, const FlightOptions& o) {
  FlightRun run;
  const std::string log_path = output_path(o.tag + "_sim.csv");
  const double tail = o.tail;
  dds::Participant participant;
  dds::Writer<mato_msg_Trajectory> plan_writer(participant, dds::topics::trajectory);
  // Every command, to find the first that tracks the plan: in lock-step, command number s
  // answers the state at sim time (s - 1) x period.
  dds::Reader<mato_msg_JointCommand> commands(participant, dds::topics::joint_command,
                                              dds::profiles::command.with_history_depth(0));
  dds::Sample<mato_msg_Trajectory> msg =
      dds::to_msg(plan, o.plan_id, mini_cheetah().config.joint_order());
  plan_writer.publish(msg);  // latched: mato-mpc gets it when it discovers us

  // mato-mpc gets the plan before mato-sim starts stepping (in lock-step the sim moves only on
  // commands). A flying start must find the robot in the plan's first state, or a plan that
  // reaches it late finds the robot already 5 cm on and is refused. A start from a stand then
  // begins when the supervisor's settle ends, not at the sim time the plan's delivery raced to:
  // canter_from_rest started at 0.800 s here and at 0.814 s under CI's load, and fell there.
  ChildProcess mpc(MATO_MPC_EXECUTABLE,
                   std::vector<std::string>{"--config", mpc_config(o), "--log-level", "warn"});
  if (!plan_writer.wait_for_readers(1, 30 * kSecond) || !plan_writer.wait_for_acks(10 * kSecond)) {
    run.problem = "mato-mpc did not take the plan within 40 s";
  }
  std::vector<std::string> sim_args{"--motion",    kDeploy + "/motions/" + o.motion + ".yaml",
                                    "--clock",     "lockstep",
                                    "--spawn",     "standing",
                                    "--log",       log_path,
                                    "--log-level", "warn"};
  if (o.sim_time_step) {
    // The MPC commands every 2 ms: a step that does not divide it would change the command rate.
    const double step = *o.sim_time_step;
    const long steps_per_command = std::lround(2e-3 / step);
    ensure(steps_per_command >= 1 && std::abs(steps_per_command * step - 2e-3) < 1e-12,
           "FlightOptions::sim_time_step {} s does not divide the 2 ms command period", step);
    for (const std::string& a :
         {std::string("--time-step"), fmt::format("{}", step), std::string("--steps-per-command"),
          std::to_string(steps_per_command)})
      sim_args.push_back(a);
  }
  ChildProcess sim(MATO_SIM_EXECUTABLE, sim_args);
  // mato-sim starts disarmed: armed as an operator would, before it applies a command.
  if (const std::string problem = arm_sim(participant); !problem.empty() && run.problem.empty())
    run.problem = "mato-sim: " + problem;
  const Nanoseconds deadline = monotonic_ns() + 150 * kSecond;
  std::uint64_t last_seq = 0;
  bool finished = !run.problem.empty();  // mato-mpc never took the plan: nothing to fly
  while (!finished) {
    for (auto& s : commands.take(512)) {
      const std::uint64_t seq = s.data->header.seq;
      last_seq = std::max(last_seq, seq);
      if (run.plan_start < 0 && s.data->plan_id == o.plan_id)
        run.plan_start = static_cast<double>(seq - 1) * kControlPeriod;
    }
    const double sim_time = static_cast<double>(last_seq) * kControlPeriod;
    if (run.plan_start >= 0 && sim_time >= run.plan_start + plan.duration() + tail) finished = true;
    if (!finished && run.plan_start < 0 && sim_time > 10.0) {
      run.problem = "the plan never started (10 s of sim time)";
      break;
    }
    if (!finished && monotonic_ns() > deadline) {
      run.problem = "timed out after 150 s (wall) at sim time " + std::to_string(sim_time);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  sim.send_signal(SIGINT);
  const auto summary = sim.read_line(20 * kSecond);
  run.sim_summary = summary ? *summary : "(no summary)";
  const auto sim_exit = sim.wait_exit(20 * kSecond);
  mpc.send_signal(SIGINT);
  const auto mpc_exit = mpc.wait_exit(20 * kSecond);
  if (run.problem.empty() && sim_exit != 0) run.problem = "mato-sim did not exit cleanly";
  if (run.problem.empty() && mpc_exit != 0) run.problem = "mato-mpc did not exit cleanly";
  try {
    run.log = report::load_flight_log(log_path, mini_cheetah().model);
  } catch (const Error& e) {
    if (run.problem.empty()) run.problem = e.what();  // no log (or an empty one): nothing flown
  }
  run.ok = run.problem.empty();
  return run;
}

Tracking track(const FlightRun& run, const motion::Trajectory& plan) {
  Tracking out;
  out.metrics.failure = "nothing flown";
  const std::vector<report::FlightSample>& log = run.log.samples;
  if (run.plan_start < 0 || log.empty() || log.back().time < run.plan_start) return out;
  const report::TrackingSeries series =
      report::tracking_series(run.log, plan, mini_cheetah().model, run.plan_start);
  // The series covers the log from its first sample at or after the plan's start on.
  const std::size_t first = log.size() - series.plan_time.size();
  // Both yaws counted from the start: the robot's from where it stood, the plan's from its first
  // knot.
  const double yaw0 = series.yaw.front();
  const double yaw_ref0 = report::yaw_of(plan.knots.front().orientation());
  double sq_yaw = 0.0, sq_lz = 0.0;
  int n_plan = 0;
  const double last_time = log.back().time;
  for (std::size_t i = 0; i < series.plan_time.size(); ++i) {
    const double t = series.plan_time[i];
    // One sample per control period (the log has every 1 ms physics step).
    const double ticks = t / kControlPeriod;
    if (std::abs(ticks - std::round(ticks)) > 1e-6) continue;
    const report::FlightSample& row = log[first + i];
    const Quat q_base(row.q[6], row.q[3], row.q[4], row.q[5]);
    TrackingSample s;
    s.time = t;
    s.yaw = series.yaw[i] - yaw0;
    s.yaw_ref = series.yaw_ref[i] - yaw_ref0;
    s.lz = series.angular_momentum[i].z();
    s.lz_ref = series.angular_momentum_ref[i].z();
    s.up = q_base.toRotationMatrix()(2, 2);
    s.height = row.q[2];
    out.samples.push_back(s);
    out.min_up = std::min(out.min_up, s.up);
    out.body_contact = out.body_contact || row.body_contact;
    out.peak_lz = std::abs(s.lz) > std::abs(out.peak_lz) ? s.lz : out.peak_lz;
    out.peak_lz_ref = std::abs(s.lz_ref) > std::abs(out.peak_lz_ref) ? s.lz_ref : out.peak_lz_ref;
    if (std::abs(t - plan.duration()) < 0.5 * kControlPeriod) {
      out.yaw_at_plan_end = s.yaw;
      out.up_at_plan_end = s.up;
    }
    if (t <= plan.duration() + 1e-9) {
      const double e_yaw = std::abs(s.yaw - s.yaw_ref), e_lz = std::abs(s.lz - s.lz_ref);
      out.max_yaw_error = std::max(out.max_yaw_error, e_yaw);
      out.max_lz_error = std::max(out.max_lz_error, e_lz);
      sq_yaw += e_yaw * e_yaw;
      sq_lz += e_lz * e_lz;
      ++n_plan;
    }
  }
  if (n_plan > 0) {
    out.rms_yaw_error = std::sqrt(sq_yaw / n_plan);
    out.rms_lz_error = std::sqrt(sq_lz / n_plan);
  }
  double sum = 0.0;
  int n = 0;
  for (const TrackingSample& s : out.samples) {
    if (s.time + run.plan_start >= last_time - 0.1) {
      sum += s.yaw;
      ++n;
    }
  }
  out.final_yaw = n > 0 ? sum / n : 0.0;
  out.final_height = out.samples.empty() ? 0.0 : out.samples.back().height;
  out.metrics = report::flight_metrics(series, run.log, plan);
  return out;
}

std::string verdict_line(const report::FlightMetrics& m) {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "verdict %s: yaw %.1f deg (plan %.1f, final error %.1f, worst after the end %.1f), xy error %.3f m, "
      "min up %.2f (plan time %.2f s), base >= %.3f m after the end, end |v| %.3f m/s |omega| %.3f rad/s, "
      "%.2f s flown after the end%s",
      m.verdict ? "pass" : "FAIL", m.yaw_change_deg, m.planned_yaw_change_deg, m.yaw_error_deg,
      m.max_yaw_error_after_end_deg, m.xy_error, m.min_up, m.min_up_time, m.min_height_after_end,
      m.end_speed, m.end_omega, m.time_after_end, m.zero_gravity ? " (zero gravity)" : "");
  return std::string(line) + (m.failure.empty() ? "" : " [" + m.failure + "]");
}

void write_tracking_csv(const std::string& path, const Tracking& tracking) {
  std::ofstream out(path);
  ensure(out.good(), "{}: cannot write", path);
  out << "time,yaw,yaw_ref,L_z,L_z_ref,up,height\n";
  out.precision(9);
  for (const TrackingSample& s : tracking.samples) {
    out << s.time << ',' << s.yaw << ',' << s.yaw_ref << ',' << s.lz << ',' << s.lz_ref << ','
        << s.up << ',' << s.height << '\n';
  }
}

}  // namespace mato::test::flight
