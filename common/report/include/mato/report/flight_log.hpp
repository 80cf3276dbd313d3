#pragma once
// A mato-sim full-rate log (common/sim StateLog: one CSV row per physics step, columns named)
// read back as states of the robot model, for reports and the demo.
#include <string>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"

namespace mato::report {

struct FlightSample {
  double time = 0.0;                                      // sim time, s
  motion::ConfigVector q = motion::ConfigVector::Zero();  // in the model's q order
  motion::VelocityVector v = motion::VelocityVector::Zero();
  motion::ContactSet contacts{};
  motion::LegVectors forces =
      motion::LegVectors::Zero();  // foot contact forces, world, N (column = leg)
  bool body_contact = false;       // a link other than a foot touches the terrain (a fall)
};

struct FlightLog {
  std::vector<FlightSample> samples;  // increasing sim time
};

// Joints are matched to the model by their column names (q_<joint>, qd_<joint>), so a log is
// read correctly whatever order the simulator wrote. Foot forces (force_<leg>_<x|y|z>) are read
// where the log has them (zero otherwise). Throws mato::Error naming the file, and
// the line and column, for a missing column, a non-number, or times that go backwards.
FlightLog load_flight_log(const std::string& path, const model::Model& model);

}  // namespace mato::report
