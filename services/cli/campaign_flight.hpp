#pragma once
// One trial of `mato campaign`: a perturbed flight of a plan, flown by its own mato-sim (ODE,
// lock-step, the perturbation drawn from the trial's seed) and mato-mpc on their own DDS
// domain, judged over the whole sim log by report::flight_metrics.
#include <cstdint>
#include <optional>
#include <string>

#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/report/flight_metrics.hpp"

namespace mato::cli::campaign {

// --mpc-settings as YAML text: top-level keys, and keys for under `control:`.
struct MpcSettingsOverlay {
  std::string top_level;
  std::string control;
  bool empty() const { return top_level.empty() && control.empty(); }
};

// What every trial shares.
struct CampaignSetup {
  std::string motion_file;        // the motion spec (the sim's world, spawn, gravity)
  std::string robot_yaml;         // <robots>/<robot>.yaml
  std::string perturbation_file;  // ranges YAML
  std::string controller = "centroidal_mpc";
  std::string contact =
      "none";  // mato-mpc's contact_sensing (the knee detector alone, as on the robot)
  std::string base_state = "ground_truth";  // mato-mpc's base_state: ground_truth | estimated
  std::string sim_executable, mpc_executable;
  std::string cyclone_config;  // CYCLONEDDS_URI for the children (and this process)
  // Further mato-mpc settings (read_mpc_settings checks them): top-level keys (YAML text of a
  // mapping, e.g. an `estimator:` block) appended to each trial's mato-mpc.yaml, and keys under
  // its `control:` beside the campaign's controller and supervisor (YAML text of a mapping, e.g.
  // `centroidal_mpc: {foothold: {velocity_gain: 0.17}}`).
  MpcSettingsOverlay mpc_settings;
  double tail = 5.0;            // s of sim time past the plan's duration (the demo's)
  double wall_timeout = 300.0;  // s per flight
  std::uint64_t plan_id = 1;
};

struct TrialResult {
  int trial = 0;
  std::uint64_t seed = 0;
  std::uint32_t domain = 0;
  std::string directory;
  std::string perturbation_json;  // what mato-sim recorded ("" if it never started)
  double plan_start = -1.0;       // sim time of plan time 0 (-1: never started)
  bool flown = false;             // both processes ran and the log was read
  std::string problem;            // why not
  report::FlightMetrics metrics;  // metrics.verdict false unless flown
  double wall_seconds = 0.0;
};

// The YAML mapping in `path`, split for CampaignSetup::mpc_settings. Throws mato::Error naming
// the file if it is not a mapping or sets a key the campaign writes itself (robot, loop, clock,
// base state, contact sensing, control.controller, control.supervisor...), since each trial's
// settings must be the campaign's.
MpcSettingsOverlay read_mpc_settings(const std::string& path);

// Runs one trial in `directory` (created): mato-sim.log, mato-mpc.log, mato-mpc.yaml, sim.csv,
// perturbation.json. Never throws for a failed flight: the result says what went wrong.
TrialResult fly_trial(const CampaignSetup& setup, const model::Robot& robot,
                      const motion::Trajectory& plan, int trial, std::uint64_t seed,
                      std::uint32_t domain, const std::string& directory);

}  // namespace mato::cli::campaign
