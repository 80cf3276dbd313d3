#pragma once
// JSON files of trajectories (`mato plan --out plan.json`). The format is columnar, one array per
// quantity, so it loads directly into numpy / pandas:
//   {"format": "mato.trajectory", "version": 1, "robot": "...", "motion": "...",
//    "time": [N], "q": [N][19], "v": [N][18], "tau": [N][12], "forces": [N][4][3],
//    "h": [N][6], "com": [N][3], "feet": [N][4][3], "contacts": [N][4] (booleans)}
// Numbers are written with the shortest representation that reads back to the same double, so
// a write/read round trip is exact.
#include <string>

#include "mato/motion/trajectory.hpp"

namespace mato::motion {

std::string trajectory_to_json(const Trajectory& trajectory, int indent = -1);
// `source` names the text in errors (a file name).
Trajectory trajectory_from_json(const std::string& text, const std::string& source);

void save_trajectory(const Trajectory& trajectory, const std::string& path);
Trajectory load_trajectory(const std::string& path);

}  // namespace mato::motion
