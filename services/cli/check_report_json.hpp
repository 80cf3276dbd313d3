#pragma once
// The checker's report (mato::check) as JSON, for `mato check --json` and for the "check"
// object `mato plan` adds to its plan file:
//   {"verdict": "pass"|"fail", "robot", "motion", "knots", "failed": n,
//    "checks": {"<kind>": {"verdict": "pass"|"fail"|"n/a", "worst", "bound", "sense": "<="|">=",
//                          "unit", "knot", "time", "where", "samples", "violations", "note"}}}
// Non-finite worst values (a stance foot with no terrain under it) are written as null.
#include <string>

#include <nlohmann/json.hpp>

#include "mato/check/report.hpp"

namespace mato::cli {

nlohmann::json check_report_json(const check::CheckReport& report);

// Writes the trajectory file with `report` as its extra "check" object (the trajectory loader
// ignores the field, so the file still reads back as a trajectory).
void save_trajectory_with_check(const std::string& trajectory_json,
                                const check::CheckReport& report, const std::string& path);

}  // namespace mato::cli
