#pragma once
// The report store: what `mato report` reads (and, with --compute, fills).
//   <store>/plans/<motion>.<variant>.json       plan records (mato::report::PlanRecord);
//                                               variants: alternating, hierarchical,
//                                               paper_alternating, paper_hierarchical,
//                                               srbm_ik, wbd_only
//   <store>/flights/<name>/flight.json           one execution in mato-sim: {"motion",
//                                               "controller", "robot", "plan_start_s",
//                                               "plan": "plan.json", "log": "sim.csv"}
//   <store>/campaigns/<name>/campaign.csv       a Monte Carlo campaign's table (mato campaign
//                                               --out <store>/campaigns/<name>)
// `deploy/mato-dev demo` writes flights; `mato plan --store` and `mato report --compute` write
// plans.
#include <optional>
#include <string>
#include <vector>

#include "mato/report/plan_record.hpp"

namespace mato::cli {

struct FlightEntry {
  std::string directory;
  std::string motion, controller, robot;
  double plan_start_s = 0.0;
  std::string plan_path, log_path;  // absolute
};

std::string plan_path(const std::string& store, const std::string& motion,
                      const std::string& variant);
// Every <store>/plans/*.json, sorted by file name.
std::vector<std::string> stored_plan_paths(const std::string& store);
std::optional<report::PlanRecord> find_plan(const std::string& store, const std::string& motion,
                                            const std::string& variant);
// <directory>/flight.json. Throws mato::Error naming the file when it is missing or malformed.
FlightEntry read_flight_entry(const std::string& directory);
// Every <store>/flights/*/flight.json, sorted by directory name. Throws mato::Error naming the
// file for a malformed one.
std::vector<FlightEntry> find_flights(const std::string& store);
void write_flight_entry(const FlightEntry& entry);
// Every <store>/campaigns/* directory that holds a campaign.csv, sorted.
std::vector<std::string> find_campaigns(const std::string& store);

}  // namespace mato::cli
