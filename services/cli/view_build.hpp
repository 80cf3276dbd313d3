#pragma once
// One replay from the user's files: a plan, optionally the flight that flew it, the motion spec
// for the terrain and the robot for the model. Shared by `mato view` and `mato report`.
#include <optional>
#include <string>

#include "view_scene.hpp"

namespace mato::cli {

struct ViewFlight {
  std::string log_path;       // sim.csv
  double plan_start_s = 0.0;  // sim time of the plan's start
  std::string label;          // e.g. the controller
  std::string robot;          // flight.json's robot; empty when unknown (a bare sim.csv)
};

struct ViewInputs {
  std::string plan_path;
  std::optional<ViewFlight> flight;
  std::string motion;      // spec file or name; empty: the plan's motion
  std::string robots_dir;  // empty: robots/ beside the spec's folder
  double lead_s = 0.5;     // flight shown from this long before the plan's start
  double tail_s = 2.0;     // to this long after the plan's end
};

// Throws mato::Error naming the file and what is wrong: a missing or malformed plan, spec or
// log, a plan for another robot than the spec's or the flight's.
ViewScene build_view_scene(const ViewInputs& inputs);

}  // namespace mato::cli
