#pragma once
// The campaign's table: one row per trial (seed, the perturbation's headline values, verdict,
// yaw error, worst tracking errors), as CSV and Markdown, and the one-line tally.
#include <string>
#include <vector>

#include "campaign_flight.hpp"

namespace mato::cli::campaign {

// The perturbation's headline values from mato-sim's record (nan when absent).
struct PerturbationSummary {
  double total_mass_scale, friction, torque_limit_scale, ground_height, push_impulse, push_time,
      latency, sensor_noise;
};
PerturbationSummary summarise(const std::string& perturbation_json);

void write_csv(const std::vector<TrialResult>& results, const std::string& path);
void write_markdown(const std::vector<TrialResult>& results, const std::string& title,
                    const std::string& path);
// "3 of 5 trials pass (60 %)"
std::string tally(const std::vector<TrialResult>& results);

}  // namespace mato::cli::campaign
