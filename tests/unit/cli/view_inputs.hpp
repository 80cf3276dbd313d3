#pragma once
// Inputs of the `mato view` tests, made by the real binaries once per test process: a twisting
// jump planned by `mato plan --local` (one iteration: the view needs a plan, not a good one) and
// a 0.6 s mato-sim log of the robot dropped from 0.1 m without a controller (a real flight log
// with contacts and forces, in a second, on the DDS domain given).
#include <string>

namespace mato::test {

struct ViewInputs {
  std::string dir;      // a fresh temp directory holding both
  std::string plan;     // <dir>/plan.json
  std::string sim_log;  // <dir>/drop.csv
};

// Throws std::runtime_error with the tool's stderr when a tool fails.
ViewInputs make_view_inputs(const std::string& stem, int domain_id);

}  // namespace mato::test
