#pragma once
// The alternating scheme of Fig. 3 with its whole-body half as a parameter: CEN runs here, the
// WholeBodyLevel runs each WBD solve wherever it lives (in this process for plan(), on a
// mato-wbd worker over DDS for mato-cen). One loop, one policy, one set of stop reasons.
#include <atomic>
#include <string>

#include "mato/centroidal/options.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/reference.hpp"
#include "mato/consensus/cen_step.hpp"
#include "mato/consensus/options.hpp"
#include "mato/consensus/plan_result.hpp"
#include "mato/consensus/wbd_step.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/ocp/fddp.hpp"

namespace mato::consensus {

// What the whole-body half of one iteration gives back.
struct WholeBodyOutcome {
  // A solve returned a trajectory or a usable answer. False: none could be run, none answered
  // (no worker, a dead worker, a timeout, a cancel) or it could not solve at all (it threw, it
  // refused the reference); `reason` says which. The statistics are kept either way.
  bool returned = false;
  bool usable = false;     // trajectory and feedback can be used
  bool cancelled = false;  // stopped on the plan's cancel flag
  std::string reason;      // a whole sentence, "iteration N: ...", when not usable
  double seconds = 0.0;    // wall clock of the solve
  // FDDP's status when the solve ran here; a remote answer carries only its message.
  ocp::SolveStatus status = ocp::SolveStatus::MaxIterations;
  std::string message;  // the solver's own words
  int solver_iterations = 0;
  motion::Trajectory trajectory;            // may be present even when not usable
  centroidal::WholeBodyReference feedback;  // for the next CEN solve; present when usable
};

// Copies the solve's statistics (time, status, message, iterations) into the iteration's record.
void record_wholebody_stats(const WholeBodyOutcome& wbd, IterationRecord& record);

class WholeBodyLevel {
 public:
  virtual ~WholeBodyLevel() = default;
  // The WBD solve of `task` tracking `cen`, a usable CEN step. An unsolvable reference is an
  // outcome, not an exception; an exception fails the plan with its message.
  virtual WholeBodyOutcome solve(const WholeBodyTask& task, const CenStep& cen) = 0;
};

struct AlternationSettings {
  centroidal::CentroidalOptions centroidal;
  ConsensusPolicy policy;
  bool warm_start_centroidal = true;               // CEN of iteration k+1 starts from that of k
  IntermediateCentroidal intermediate_centroidal;  // CEN solves a later iteration continues from
};

// The settings ConsensusOptions stand for (SRBM+IK: one iteration, ellipsoid off).
AlternationSettings alternation_settings(const ConsensusOptions& options);

// Runs iterations until the policy stops (Done), a solve fails (Failed) or `cancel` (may be
// null; read between solves and by the CEN solve after every Ipopt iteration; the whole-body
// level stops its own solve, see WholeBodyOutcome::cancelled) is set (Cancelled). `progress` (may
// be empty) is called on the calling thread before each iteration and after each solve. A solver or
// level exception fails the plan with its message; a bad policy (check_policy) throws mato::Error,
// and an exception from `progress` is the caller's and propagates. `robot` (the one `problem`
// was made for) gives each iteration's inertia residual (consensus::inertia_residual).
PlanResult alternate(const centroidal::CentroidalProblem& problem, const model::Robot& robot,
                     const AlternationSettings& settings, WholeBodyLevel& wholebody,
                     const ProgressCallback& progress = {},
                     const std::atomic<bool>* cancel = nullptr);

}  // namespace mato::consensus
