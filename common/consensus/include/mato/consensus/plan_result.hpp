#pragma once
// What a plan returns: one record per alternating iteration, the final trajectories, and a
// done / failed / cancelled status with a reason a person can act on.
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "mato/centroidal/solution.hpp"
#include "mato/consensus/options.hpp"
#include "mato/core/types.hpp"
#include "mato/motion/residuals.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/ocp/fddp.hpp"

namespace mato::consensus {

struct IterationRecord {
  int iteration = 0;                     // 1-based
  double cen_s = 0.0;                    // wall clock of the CEN step
  double wbd_s = 0.0;                    // wall clock of the WBD step (or of the IK fit)
  motion::ConsensusResiduals residuals;  // CEN against WBD of this iteration (Table I)
  centroidal::SolveStatus cen_status = centroidal::SolveStatus::InvalidProblem;
  std::string cen_message;  // Ipopt's reason
  int cen_solver_iterations = 0;
  ocp::SolveStatus wbd_status = ocp::SolveStatus::MaxIterations;
  std::string wbd_message;  // FDDP's reason (or the IK fit's)
  int wbd_solver_iterations = 0;
  bool wbd_ran = false;  // false when the iteration stopped after CEN
};

// The residuals a plan ends with: those of the last iteration whose WBD ran (zeros if none).
// An iteration that stopped after its CEN solve compared nothing: its zero residuals are not
// an agreement. The one definition for every record of iterations that has `wbd_ran` and
// `residuals` (PlanResult, report::PlanRecord).
template <typename Iterations>
motion::ConsensusResiduals final_residuals(const Iterations& iterations) {
  for (auto it = std::rbegin(iterations); it != std::rend(iterations); ++it)
    if (it->wbd_ran) return it->residuals;
  return {};
}

// Wall clock of each level summed over the iterations (any record with cen_s and wbd_s).
template <typename Iterations> double cen_seconds(const Iterations& iterations) {
  double total = 0.0;
  for (const auto& it : iterations) total += it.cen_s;
  return total;
}
template <typename Iterations> double wbd_seconds(const Iterations& iterations) {
  double total = 0.0;
  for (const auto& it : iterations) total += it.wbd_s;
  return total;
}

enum class PlanStatus { Done, Failed, Cancelled };
const char* to_string(PlanStatus status);

struct PlanResult {
  PlannerKind planner = PlannerKind::Consensus;
  PlanStatus status = PlanStatus::Failed;
  std::string reason;      // why it failed or stopped; empty when done
  bool ellipsoid = false;  // whether CEN optimised the ellipsoid inertia
  std::vector<IterationRecord> iterations;
  motion::Trajectory trajectory;                // final whole-body trajectory (the plan)
  motion::Trajectory centroidal_trajectory;     // final CEN trajectory as a motion::Trajectory
  centroidal::CentroidalTrajectory centroidal;  // final CEN solution (ellipsoid, forces, ...)
  // Equimomental-ellipsoid semi-axes of the final CEN solution per knot: the decision
  // variables e when the ellipsoid was on, else the fit of the inertia CEN used (I_crb from
  // WBD, or the constant I_crb(q0) for SRBM+IK). Empty if no CEN solution exists.
  std::vector<Vec3> semi_axes;

  bool done() const { return status == PlanStatus::Done; }
  double cen_seconds() const { return consensus::cen_seconds(iterations); }
  double wbd_seconds() const { return consensus::wbd_seconds(iterations); }
  // consensus::final_residuals of the iterations.
  motion::ConsensusResiduals final_residuals() const {
    return consensus::final_residuals(iterations);
  }
};

// Reported when an iteration starts (the record holds only its number) and after each half of
// it (the record is partial after CEN: wbd_ran false).
struct Progress {
  enum class Stage { Starting, Centroidal, WholeBody };
  Stage stage = Stage::Starting;
  int max_iterations = 0;
  double elapsed_s = 0.0;  // since the iterations started (alternate())
  IterationRecord record;
};
using ProgressCallback = std::function<void(const Progress&)>;

}  // namespace mato::consensus
