#pragma once
// The motions mato-cen can plan by name: <motions_dir>/<name>.yaml (deploy/motions), resolved by
// mato::motion::MotionCatalog as `mato plan --local` resolves them. A PlanRequest normally
// carries the whole spec; one with duration_ns = 0 and no stance intervals names a motion of
// this directory instead (`mato plan --motion twisting_jump`).
#include <string>
#include <vector>

#include "mato/dds/messages.hpp"
#include "mato/motion/motion_catalog.hpp"
#include "mato/motion/motion_spec.hpp"

namespace mato::planning {

// Whether the request names a motion rather than carrying one.
bool names_a_motion(const mato_msg_PlanRequest& msg);

class MotionCatalog {
 public:
  // `motions_dir` may be empty: then no motion is known by name.
  MotionCatalog(std::string motions_dir, std::string robots_dir);

  std::vector<std::string> known() const;
  // The spec of the named request: the file's, with options.consensus_iterations replaced when
  // the request sets it, and the whole-body limits it flags (has_force_rate,
  // has_swing_clearance). Throws mato::Error: "unknown motion 'x' (known: canter, ... in dir)",
  // the file's own error, or a bad limit named ("PlanRequest.options.force_rate ...").
  motion::MotionSpec load(const mato_msg_PlanRequest& msg) const;

 private:
  motion::MotionCatalog catalog_;
};

}  // namespace mato::planning
