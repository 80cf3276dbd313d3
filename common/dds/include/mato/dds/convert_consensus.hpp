#pragma once
// The two references of the alternating scheme (paper Fig. 3) <-> their IDL samples:
//  * CentroidalWork <-> CentroidalReference: what mato-cen hands a mato-wbd worker, complete
//    in itself (the centroidal reference wholebody::CentroidalReference, the motion, who is to
//    answer);
//  * WholeBodyAnswer <-> WholeBodyReference: the worker's answer, the whole-body trajectory
//    (the plan, if it is the last iteration) and the feedback centroidal::WholeBodyReference
//    that the next CEN solve tracks.
// Knot times travel as int64 nanoseconds (within 0.5 ns, see convert_trajectory.hpp); every
// other number comes back bit for bit. Built as its own target, mato::dds_consensus, so that
// mato::dds does not link the solvers whose types these are.
#include <cstdint>
#include <string>

#include "mato/centroidal/reference.hpp"
#include "mato/dds/sample.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/wholebody/centroidal_reference.hpp"

namespace mato::dds {

// How one solve went (IDL SolveStats). message is cut to what the wire holds (127 bytes).
struct SolveStatsData {
  bool converged = false;
  int solver_iterations = 0;
  double solve_time_s = 0.0;
  double cost = 0.0;
  double constraint_violation = 0.0;
  std::string message;
  bool operator==(const SolveStatsData&) const = default;
};

// CEN -> WBD: iteration `iteration` of plan `plan_id`, for the worker named `worker`, from the
// planner named `planner` (the plan's owner in its attempt `attempt`).
struct CentroidalWork {
  std::uint64_t plan_id = 0;
  std::uint32_t iteration = 1;  // from 1
  bool continued = false;       // a later iteration continues from this solve (it may stop early)
  std::string worker;
  std::string planner;
  std::uint32_t attempt = 0;  // PlanClaim.attempt: a moved plan starts again from iteration 1
  SolveStatsData stats;       // of the CEN solve that made the reference
  motion::MotionSpec spec;
  // The request's planner_kind and weights as mato-cen accepted them ("" for the defaults); the
  // worker parses them (services/common planner_choice).
  std::string planner_kind, weights;
  wholebody::CentroidalReference reference;
};

// WBD -> CEN, answering CentroidalWork (plan_id, iteration, attempt).
struct WholeBodyAnswer {
  std::uint64_t plan_id = 0;
  std::uint32_t iteration = 1;
  std::uint32_t attempt = 0;
  std::string worker;
  bool declined = false;  // not solved: the worker was busy with another planner's work
  SolveStatsData stats;
  bool usable = false;  // false: `reason` says why; `feedback` is empty
  std::string reason;   // cut to 255 bytes
  // The whole-body trajectory (may be empty when the solve failed). Its robot and motion names
  // do not travel: from_msg leaves them empty (the receiver knows the spec).
  motion::Trajectory trajectory;
  // Present exactly when usable: one knot per trajectory knot, whose CoM and momenta are the
  // trajectory's (checked by to_msg), plus footholds and I_crb.
  centroidal::WholeBodyReference feedback;
};

// Fail (mato::Error) when the work does not fit the message (knot count, names, spec bounds).
Sample<mato_msg_CentroidalReference> to_msg(const CentroidalWork& work);
Sample<mato_msg_WholeBodyReference> to_msg(const WholeBodyAnswer& answer);

// Validate first; a bad sample throws mato::Error naming the field (a bad motion inside a
// CentroidalReference is named as "CentroidalReference.request: PlanRequest...").
CentroidalWork from_msg(const mato_msg_CentroidalReference& msg);
WholeBodyAnswer from_msg(const mato_msg_WholeBodyReference& msg);

}  // namespace mato::dds
