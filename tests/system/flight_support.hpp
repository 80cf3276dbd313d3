#pragma once
// Planned maneuvers flown in the simulator (tests/system/flight_*.cpp): plan a motion offline
// in-process (mato::consensus, the CEN-WBD alternation), run mato-sim and mato-mpc as separate
// processes over DDS, both on the lock-step clock (one control period of physics per command,
// so a run does not depend on the machine's load), and read back what the robot did from the
// simulator's full-rate log (mato::report: the log, the unwrapped yaw and momentum series).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/report/flight_log.hpp"
#include "mato/report/flight_metrics.hpp"

namespace mato::test::flight {

inline const std::string kDeploy = MATO_DEPLOY_DIR;
inline constexpr double kControlPeriod = 0.002;  // 500 Hz, = 2 physics steps of 1 ms

const model::Robot& mini_cheetah();
motion::MotionSpec motion_spec(const std::string& motion);

// The final whole-body trajectory of consensus::plan for deploy/motions/<motion>.yaml, planned
// once per test binary (later calls return the cached plan). Fails the test (ADD_FAILURE) and
// returns nullptr when the planner does not finish.
struct OfflinePlan {
  motion::Trajectory trajectory;
  std::string summary;  // one line: planner status, iterations, times, residuals
};
const OfflinePlan* offline_plan(const std::string& motion);
// The same for a spec made in the test (cached under `key`).
const OfflinePlan* offline_plan(const std::string& key, const motion::MotionSpec& spec);

struct FlightOptions {
  std::string motion;  // deploy/motions/<motion>.yaml: the sim's world, gravity, spawn
  std::string controller = "centroidal_mpc";  // centroidal_mpc | convex_mpc | joint_pd
  std::string extra_control_yaml;  // more keys under `control:` (indented by 2), e.g. weights
  std::optional<Vec3> gravity;     // mato-mpc's gravity override (zero-g)
  // mato-mpc's base_state: ground_truth (the sim's base) | estimated (its state estimator on
  // the IMU and the joints, as on the robot)
  std::string base_state = "ground_truth";
  double tail = 2.5;  // s simulated after the plan's end (the verdict needs >= 2)
  std::uint64_t plan_id = 1;
  std::string tag;  // names the files in the build folder
  // The supervisor starts a plan whose first knot moves (the canter at 1 m/s) at once, the sim
  // having spawned the robot in that state (mato-mpc's supervisor.flying_start, sim only).
  bool flying_start = false;
  // mato-sim's physics step; the MPC still commands every 2 ms (steps_per_command = 2 ms / step).
  // Unset: mato-sim's own choice from the motion's gravity (1 ms, or 0.25 ms without gravity).
  std::optional<double> sim_time_step;
};

struct FlightRun {
  bool ok = false;          // both processes ran and exited cleanly
  std::string problem;      // why not
  double plan_start = -1;   // sim time at which the plan's time 0 was commanded (-1: never)
  report::FlightLog log;    // every physics step (report::load_flight_log)
  std::string sim_summary;  // mato-sim's last line
};

// Spawns mato-sim (lock-step, --duration) and mato-mpc (lock-step clock), publishes the plan,
// records the commands' plan ids to find when the plan started, waits for the sim to finish.
FlightRun fly(const motion::Trajectory& plan, const FlightOptions& options);

// Yaw and angular momentum over a flight against the plan (the Fig. 8 quantities), from
// report::tracking_series, one sample per control period, with the robot's yaw counted from its
// own yaw at the plan's start (the plan's from its first knot). The verdict is
// report::flight_metrics' over the whole log (the demo's): upright at every sample, base above
// half the plan's final height after the plan, at rest at the end, final yaw and xy against
// the plan's (zero gravity: the plan's own final yaw within 5 deg after its end).
struct TrackingSample {
  double time = 0.0;  // s of plan time (may be negative before the start, beyond its end)
  double yaw = 0.0, yaw_ref = 0.0;  // rad, unwrapped, relative to the yaw at the plan's start
  double lz = 0.0, lz_ref = 0.0;    // kg m^2/s, centroidal angular momentum about z
  double up = 1.0;      // z of the base's up axis in the world (1 upright, 0 on its side)
  double height = 0.0;  // base height, m
};
struct Tracking {
  std::vector<TrackingSample> samples;  // every control period from the plan's start
  double final_yaw = 0.0;               // rad, mean over the last 0.1 s
  double yaw_at_plan_end = 0.0;  // rad, at the plan's last knot (a jump: 0.3 s after touchdown)
  double up_at_plan_end = 1.0;
  double min_up = 1.0;         // worst uprightness from the plan's start on
  double final_height = 0.0;   // m, at the end
  bool body_contact = false;   // anything but a foot touched the ground after the start
  double max_yaw_error = 0.0;  // rad, over the plan
  double rms_yaw_error = 0.0;
  double max_lz_error = 0.0;  // kg m^2/s, over the plan
  double rms_lz_error = 0.0;
  double peak_lz = 0.0, peak_lz_ref = 0.0;  // largest |L_z| reached / planned
  report::FlightMetrics metrics;  // the whole-log verdict (metrics.verdict, metrics.failure)
};
Tracking track(const FlightRun& run, const motion::Trajectory& plan);

// The whole-log figures in one line: "verdict pass|fail (...): yaw_err ... xy_err ... min_up ...".
std::string verdict_line(const report::FlightMetrics& m);

// time, yaw, yaw_ref, L_z, L_z_ref (and up, height) as CSV, one row per sample.
void write_tracking_csv(const std::string& path, const Tracking& tracking);

// <build>/flight/<name>
std::string output_path(const std::string& name);

}  // namespace mato::test::flight
