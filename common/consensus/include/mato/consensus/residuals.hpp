#pragma once
// Consensus residuals between the two levels of one iteration, exactly as Table I: for CoM,
// end effectors (summed over the 4 legs) and angular momentum, the sum over knots of the
// Euclidean norm of the CEN - WBD error (motion::consensus_residuals).
#include "mato/consensus/cen_step.hpp"
#include "mato/consensus/wbd_step.hpp"
#include "mato/motion/residuals.hpp"

namespace mato::consensus {

motion::ConsensusResiduals residuals(const CenStep& cen, const WbdStep& wbd);

}  // namespace mato::consensus
