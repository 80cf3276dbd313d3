#pragma once
// Consensus residuals between the two levels of one iteration, exactly as Table I: for CoM,
// end effectors (summed over the 4 legs) and angular momentum, the sum over knots of the
// Euclidean norm of the CEN - WBD error (motion::consensus_residuals).
#include "mato/centroidal/solution.hpp"
#include "mato/consensus/cen_step.hpp"
#include "mato/consensus/wbd_step.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/residuals.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::consensus {

motion::ConsensusResiduals residuals(const CenStep& cen, const WbdStep& wbd);

// Not in Table I (issue 26): the inertia residual, kg m^2, the sum over knots of the Frobenius
// norm of I_cen[k] - I_crb(q_wbd[k]): the inertia CEN's l = I omega used at each knot (the
// ellipsoid's when it optimised one, else the I_crb fed back from the previous WBD, or the
// constant I_crb(q0) in a first iteration and in SRBM+IK) against the composite rigid-body
// inertia of the whole-body configuration at that knot (world axes, about the CoM). Throws
// mato::Error when the two have different knot counts.
double inertia_residual(const centroidal::CentroidalTrajectory& cen, const motion::Trajectory& wbd,
                        const model::Robot& robot);

// Every residual of one iteration, Table I's and the inertia, of a whole-body trajectory against
// the CEN step it tracked. Throws mato::Error when the two are on different time grids.
motion::ConsensusResiduals iteration_residuals(const CenStep& cen, const motion::Trajectory& wbd,
                                               const model::Robot& robot);

}  // namespace mato::consensus
