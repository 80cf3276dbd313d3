#include "campaign_flight.hpp"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "mato/core/clock.hpp"
#include "mato/core/error.hpp"
#include "mato/core/yaml.hpp"
#include "mato/dds/convert_trajectory.hpp"
#include "mato/dds/dds.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/report/flight_log.hpp"
#include "subprocess.hpp"

namespace mato::cli::campaign {

namespace {

// mato-sim starts disarmed, as the gateway does: the campaign arms each trial's simulator as an
// operator would (mato arm), an ArmRequest once it reads mato/arm, then its SimStatus saying
// armed. Throws mato::Error if it does not within `timeout_s`, or at once when it exits.
void arm_sim(const dds::Participant& participant, Subprocess& sim, double timeout_s) {
  const Nanoseconds timeout = to_nanoseconds(timeout_s);
  dds::Writer<mato_msg_ArmRequest> writer(participant, dds::topics::arm);
  dds::Reader<mato_msg_SimStatus> statuses(participant, dds::topics::sim_status);
  const Nanoseconds appear_by = monotonic_ns() + timeout;
  while (!writer.wait_for_readers(1, std::min<Nanoseconds>(timeout, 100'000'000))) {
    if (!sim.running()) fail("mato-sim exited before it was armed (see mato-sim.log)");
    if (monotonic_ns() > appear_by)
      fail("mato-sim did not appear on mato/arm within {} s", timeout_s);
  }
  mato_msg_ArmRequest msg{};
  msg.arm = true;
  dds::assign(msg.source, std::string("mato campaign"), "source");
  dds::assign(msg.reason, std::string("campaign trial"), "reason");
  writer.publish(msg);
  const Nanoseconds deadline = monotonic_ns() + timeout;
  while (monotonic_ns() < deadline) {
    statuses.wait_for_data(50'000'000);
    for (auto& received : statuses.take_valid(16))
      if (received.data->armed) return;
    if (!sim.running()) fail("mato-sim exited before it was armed (see mato-sim.log)");
  }
  fail("mato-sim did not say armed within {} s", timeout_s);
}

namespace fs = std::filesystem;
constexpr Nanoseconds kSecond = 1'000'000'000;
constexpr double kControlPeriod = 0.002;  // mato-mpc at 500 Hz

// The top-level keys write_mpc_config sets.
// `control:` is written by the campaign too; its keys other than controller and supervisor may
// come from --mpc-settings (read_mpc_settings).
const std::vector<std::string> kCampaignMpcKeys = {
    "robot",           "loop",       "start_checks", "executed_plans_file", "status_rate_hz",
    "contact_sensing", "base_state", "gravity"};

std::string write_mpc_config(const CampaignSetup& s, const motion::MotionSpec& spec,
                             const fs::path& dir) {
  const fs::path path = dir / "mato-mpc.yaml";
  std::ofstream out(path);
  out << "# mato-mpc for one campaign trial: the sim's lock-step clock (written by mato campaign)\n"
      << "robot: " << s.robot_yaml << "\n"
      << "loop: {rate_hz: 500, clock: lockstep, fifo_priority: 0, lock_memory: false}\n"
      // The sim role's health (mato-sim's status); each trial its own record of executed plans,
      // since every trial flies the same plan id.
      << "start_checks: {health: sim}\n"
      << "executed_plans_file: executed-plans\n"
      << "status_rate_hz: 20\n"
      << "contact_sensing: " << s.contact << "\n"
      << "base_state: " << s.base_state << "\n"
      << "gravity: [" << spec.gravity.x() << ", " << spec.gravity.y() << ", " << spec.gravity.z()
      << "]\n"
      << "control:\n"
      << "  controller: " << s.controller
      << "\n"
      // As the demo: the MPC's stand after the plan; flying_start because mato-sim spawns the
      // motion's first state (a plan that starts moving starts at once, docs/control.md).
      << "  supervisor: {ramp_time: 0.5, settle_time: 0.3, flying_start: true}\n";
  if (!s.mpc_settings.control.empty()) {
    out << "  # from mato campaign --mpc-settings\n";
    std::istringstream lines(s.mpc_settings.control);
    for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
  }
  if (!s.mpc_settings.top_level.empty())
    out << "# from mato campaign --mpc-settings\n" << s.mpc_settings.top_level << "\n";
  ensure(out.good(), "cannot write '{}'", path.string());
  return path.string();
}

std::string read_first_line(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

MpcSettingsOverlay read_mpc_settings(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map()) root.fail_here("--mpc-settings must be a YAML mapping of mato-mpc settings");
  for (const std::string& key : root.keys())
    for (const std::string& reserved : kCampaignMpcKeys)
      if (key == reserved)
        root[key].fail_here(
            "'{}' is set by mato campaign itself (its options: --controller, "
            "--contact, --base-state); leave it out of --mpc-settings",
            key);
  if (auto control = root.find("control")) {
    if (!control->is_map()) control->fail_here("control: must be a mapping of controller settings");
    for (const std::string& key : control->keys())
      if (key == "controller" || key == "supervisor")
        (*control)[key].fail_here(
            "control.{} is set by mato campaign itself (--controller; the supervisor of every "
            "trial is the demo's); leave it out of --mpc-settings",
            key);
  }
  // Re-emitted by yaml-cpp as block mappings, whatever style the file has (a flow-style root
  // appended after the campaign's block keys would not parse): the control block goes under the
  // campaign's own `control:`, the rest after it.
  const auto block = [&](const YAML::Node& map) {
    YAML::Emitter out;
    out << YAML::BeginMap;
    for (const auto& entry : map) out << YAML::Key << entry.first << YAML::Value << entry.second;
    out << YAML::EndMap;
    ensure(out.good(), "--mpc-settings '{}': cannot write it back: {}", path, out.GetLastError());
    return std::string(out.c_str());
  };
  YAML::Node yaml = YAML::LoadFile(path);
  MpcSettingsOverlay overlay;
  if (yaml["control"] && yaml["control"].size() > 0) overlay.control = block(yaml["control"]);
  yaml.remove("control");
  if (yaml.size() > 0) overlay.top_level = block(yaml);
  return overlay;
}

TrialResult fly_trial(const CampaignSetup& s, const model::Robot& robot,
                      const motion::Trajectory& plan, int trial, std::uint64_t seed,
                      std::uint32_t domain, const std::string& directory) {
  TrialResult r;
  r.trial = trial;
  r.seed = seed;
  r.domain = domain;
  r.directory = directory;
  r.metrics.failure = "not flown";
  const Nanoseconds wall_start = monotonic_ns();
  try {
    const fs::path dir = directory;
    fs::create_directories(dir);
    const motion::MotionSpec spec =
        motion::load_motion_spec(s.motion_file, fs::path(s.robot_yaml).parent_path().string());
    const std::string log_path = (dir / "sim.csv").string();
    const std::string record_path = (dir / "perturbation.json").string();
    fs::remove(log_path);
    fs::remove(record_path);

    dds::DomainConfig domain_config;
    domain_config.domain_id = domain;
    domain_config.cyclone_config = s.cyclone_config;
    dds::Participant participant(domain_config);
    dds::Writer<mato_msg_Trajectory> plans(participant, dds::topics::trajectory);
    // Every command: in lock-step, command number n answers the state at sim time (n - 1) x period.
    dds::Reader<mato_msg_JointCommand> commands(participant, dds::topics::joint_command,
                                                dds::profiles::command.with_history_depth(0));
    dds::Sample<mato_msg_Trajectory> msg = dds::to_msg(plan, s.plan_id, robot.config.joint_order());
    plans.publish(msg);  // latched: mato-mpc gets it when it discovers this participant

    const std::vector<std::string> env{"MATO_DOMAIN_ID=" + std::to_string(domain),
                                       "CYCLONEDDS_URI=" + s.cyclone_config};
    const double sim_duration = plan.duration() + s.tail;
    std::ostringstream duration;
    duration.precision(9);
    duration << sim_duration;
    std::vector<std::string> sim_args{"--motion",
                                      s.motion_file,
                                      "--robot",
                                      s.robot_yaml,
                                      "--clock",
                                      "lockstep",
                                      "--spawn",
                                      "standing",
                                      "--duration",
                                      duration.str(),
                                      "--log",
                                      log_path,
                                      "--perturbation",
                                      s.perturbation_file,
                                      "--seed",
                                      std::to_string(seed),
                                      "--perturbation-record",
                                      record_path,
                                      "--log-level",
                                      "warn",
                                      "--estop-file",
                                      (dir / "mato-sim.estop").string()};
    Subprocess sim(s.sim_executable, sim_args, env, (dir / "mato-sim.log").string());
    arm_sim(participant, sim, s.wall_timeout);  // lock-step: nothing steps before mato-mpc commands
    Subprocess mpc(s.mpc_executable,
                   {"--config", write_mpc_config(s, spec, dir), "--log-level", "warn"}, env,
                   (dir / "mato-mpc.log").string());
    const Nanoseconds deadline = monotonic_ns() + to_nanoseconds(s.wall_timeout);
    while (sim.running()) {
      for (auto& c : commands.take(512)) {
        if (r.plan_start < 0 && c.data->plan_id == s.plan_id)
          r.plan_start = static_cast<double>(c.data->header.seq - 1) * kControlPeriod;
      }
      if (!mpc.running()) {
        r.problem = "mato-mpc stopped during the flight (see mato-mpc.log)";
        break;
      }
      if (monotonic_ns() > deadline) {
        r.problem = "the flight took longer than the wall-clock timeout";
        break;
      }
      commands.wait_for_data(20'000'000);
    }
    for (auto& c : commands.take(4096)) {
      if (r.plan_start < 0 && c.data->plan_id == s.plan_id)
        r.plan_start = static_cast<double>(c.data->header.seq - 1) * kControlPeriod;
    }
    sim.signal(SIGTERM);
    const std::optional<int> sim_exit = sim.wait_exit(20 * kSecond);
    mpc.signal(SIGTERM);
    const std::optional<int> mpc_exit = mpc.wait_exit(20 * kSecond);
    if (r.problem.empty() && sim_exit != 0)
      r.problem = "mato-sim exited with an error (see mato-sim.log)";
    if (r.problem.empty() && mpc_exit != 0)
      r.problem = "mato-mpc exited with an error (see mato-mpc.log)";
    r.perturbation_json = read_first_line(record_path);
    if (r.problem.empty() && r.plan_start < 0) r.problem = "the plan never started";
    if (r.problem.empty()) {
      const report::FlightLog log = report::load_flight_log(log_path, robot.model);
      const report::TrackingSeries series =
          report::tracking_series(log, plan, robot.model, r.plan_start);
      r.metrics = report::flight_metrics(series, log, plan);
      r.flown = true;
    }
  } catch (const std::exception& e) {
    if (r.problem.empty()) r.problem = e.what();
  }
  if (!r.flown) {
    r.metrics.verdict = false;
    r.metrics.failure = r.problem;
  }
  r.wall_seconds = to_seconds(monotonic_ns() - wall_start);
  return r;
}

}  // namespace mato::cli::campaign
