#pragma once
// The inverse-kinematics half of the SRBM+IK baseline (Sec. V-A): the Ceres least-squares fit
// of mato::wholebody::warm_start to a CEN reference, taken as the plan itself (no DDP).
#include "mato/consensus/wbd_step.hpp"

namespace mato::consensus {

// Same result shape as wbd_step; solution.solver.status is MaxIterations with 0 FDDP
// iterations and a message naming the IK fit, the feedback is left empty (no consensus).
WbdStep ik_step(const model::Robot& robot, const motion::MotionSpec& spec,
                const wholebody::CentroidalReference& reference,
                const wholebody::WholeBodyOptions& options);

}  // namespace mato::consensus
