#pragma once
// The whole planner in one process: alternate cen_step and wbd_step (Fig. 3) under the policy,
// or run the SRBM+IK baseline, and collect a PlanResult.
#include <atomic>

#include "mato/consensus/options.hpp"
#include "mato/consensus/plan_result.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/ocp/executor.hpp"

namespace mato::consensus {

// Never throws for a spec that cannot be solved: the result says failed and why. Throws
// mato::Error only for malformed input (a spec for another robot, a bad policy, ...).
// `progress` (may be empty) is called on the calling thread after every solve. `cancel` (may
// be null) is read between solves and after every Ipopt and FDDP iteration: once it is true the
// plan stops with status Cancelled within one solver iteration and keeps what it has. The executor
// runs WBD's per-knot derivatives (nullptr: serial).
PlanResult plan(const model::Robot& robot, const motion::MotionSpec& spec,
                const ConsensusOptions& options = {}, const ProgressCallback& progress = {},
                const std::atomic<bool>* cancel = nullptr, ocp::Executor* executor = nullptr);

}  // namespace mato::consensus
