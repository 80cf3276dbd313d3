#pragma once
// The foot contact forces of a mato-sim log (columns force_<leg>_<x|y|z>, world frame, N),
// which report::FlightLog does not carry: `mato view` draws them as arrows.
#include <string>
#include <vector>

#include "mato/motion/legs.hpp"

namespace mato::cli {

struct ForceSample {
  double time = 0.0;                                   // sim time, s
  motion::LegVectors forces = motion::LegVectors::Zero();  // column = leg
};

// One sample per data row, in file order. Throws mato::Error naming the file, and the line and
// column, for a missing column or a field that is not a number.
std::vector<ForceSample> load_foot_forces(const std::string& path);

}  // namespace mato::cli
