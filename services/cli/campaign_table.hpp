#pragma once
// The campaign's table: one row per trial (seed, the perturbation's headline values, verdict,
// yaw error, worst tracking errors), as CSV and Markdown, read back from the CSV, and the
// one-line tally.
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

// One trial as the figures and the tally see it: from a TrialResult, or a row of campaign.csv.
struct TrialPoint {
  PerturbationSummary perturbation;
  bool flown = false;
  bool pass = false;
  double yaw_error_deg = 0.0;  // NaN when not flown
};

TrialPoint point_of(const TrialResult& result);
std::vector<TrialPoint> points_of(const std::vector<TrialResult>& results);
// The rows of a campaign.csv (write_csv). Throws mato::Error naming the file and the line for
// a file that is missing, has other columns, or a malformed row.
std::vector<TrialPoint> read_csv(const std::string& path);

void write_csv(const std::vector<TrialResult>& results, const std::string& path);
void write_markdown(const std::vector<TrialResult>& results, const std::string& title,
                    const std::string& path);
// "3 of 5 trials pass (60 %), 5 flown to the end"
std::string tally(const std::vector<TrialPoint>& points);

}  // namespace mato::cli::campaign
