#pragma once
// Consensus residuals between a centroidal (CEN) and a whole-body (WBD) trajectory, as reported in
// Table I of the paper: the l2 norm of the error accumulated along the horizon, i.e. the sum over
// knots of the Euclidean norm of the error at that knot. Not in Table I, and added here: the trunk
// orientation residual, the sum over knots of the geodesic angle between the two levels' base
// orientations (the feet and the momentum can agree while the trunks do not, e.g. a whole-body
// plan that ends a turn short of CEN's).
#include <span>

#include "mato/core/types.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::motion {

struct ConsensusResiduals {
  double com = 0.0;          // m: sum_k |r_cen[k] - r_wbd[k]|
  double ee = 0.0;           // m: sum_k sum_legs |p_j,cen[k] - p_j,wbd[k]|
  double am = 0.0;           // kg m^2/s: sum_k |l_cen[k] - l_wbd[k]|
  double orientation = 0.0;  // rad: sum_k angle(R_cen[k]^T R_wbd[k])
  // kg m^2: sum_k |I_cen[k] - I_crb(q_wbd[k])|_F. A Trajectory carries neither CEN's inertia
  // nor a robot model: consensus_residuals leaves it 0 and consensus::inertia_residual fills it.
  double inertia = 0.0;
};

// sum_k |a[k] - b[k]|; the spans must have equal length.
double accumulated_error(std::span<const Vec3> a, std::span<const Vec3> b);
// sum_k sum_j |a[k].col(j) - b[k].col(j)|.
double accumulated_error(std::span<const LegVectors> a, std::span<const LegVectors> b);

double com_residual(const Trajectory& cen, const Trajectory& wbd);
double ee_residual(const Trajectory& cen, const Trajectory& wbd);
double am_residual(const Trajectory& cen, const Trajectory& wbd);
double orientation_residual(const Trajectory& cen, const Trajectory& wbd);
// All but the inertia (0). The trajectories must have the same knot times (mato::Error otherwise).
ConsensusResiduals consensus_residuals(const Trajectory& cen, const Trajectory& wbd);

}  // namespace mato::motion
