#include "mato/consensus/plan.hpp"

#include <fmt/format.h>

#include <optional>

#include "mato/centroidal/problem.hpp"
#include "mato/consensus/cen_step.hpp"
#include "mato/consensus/residuals.hpp"
#include "mato/consensus/srbm_ik.hpp"
#include "mato/consensus/wbd_step.hpp"
#include "mato/core/error.hpp"
#include "stopwatch.hpp"

namespace mato::consensus {

namespace {

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(); }

// The options the chosen planner actually runs with.
struct Setup {
  centroidal::CentroidalOptions centroidal;
  ConsensusPolicy policy;
};

Setup setup(const ConsensusOptions& options) {
  Setup s{options.centroidal, options.policy};
  if (options.planner == PlannerKind::SrbmIk) {
    s.centroidal.ellipsoid = false;  // a single rigid body with the constant I_crb(q0)
    s.policy = ConsensusPolicy::hierarchical();
  }
  return s;
}

// The whole iteration loop; keeps the latest results of both levels for the PlanResult.
class Alternation {
 public:
  Alternation(const model::Robot& robot, const motion::MotionSpec& spec, const ConsensusOptions& options,
              const ProgressCallback& progress, const std::atomic<bool>* cancel, wholebody::Executor* executor)
      : robot_(robot), spec_(spec), options_(options), setup_(setup(options)), progress_(progress),
        cancel_(cancel), executor_(executor), problem_(centroidal::make_problem(spec, robot)) {
    result_.planner = options.planner;
    result_.ellipsoid = setup_.centroidal.ellipsoid.value_or(problem_.ellipsoid_default());
  }

  PlanResult run() {
    for (int iteration = 1;; ++iteration) {
      if (!iterate(iteration)) break;
      if (!another_iteration(setup_.policy, iteration, result_.iterations.back().residuals)) {
        result_.status = PlanStatus::Done;
        break;
      }
    }
    return std::move(result_);
  }

 private:
  // One CEN + WBD iteration; false when the plan stops here (failed or cancelled).
  bool iterate(int iteration) {
    if (cancelled(cancel_)) return stop(PlanStatus::Cancelled, fmt::format("cancelled before iteration {}", iteration));
    IterationRecord record;
    record.iteration = iteration;
    std::optional<CenStep> cen;
    if (!guarded(iteration, "centroidal", [&] {
          cen = cen_step(problem_, setup_.centroidal, wbd_ ? &wbd_->feedback : nullptr,
                         options_.warm_start_centroidal && cen_ ? &cen_->result : nullptr);
        }))
      return false;
    record.cen_s = cen->seconds;
    record.cen_status = cen->result.stats.status;
    record.cen_message = cen->result.stats.reason;
    record.cen_solver_iterations = cen->result.stats.iterations;
    keep_centroidal(*cen);
    report(Progress::Stage::Centroidal, record);
    if (!cen->usable()) {
      result_.iterations.push_back(record);
      return stop(PlanStatus::Failed, fmt::format("iteration {}: the centroidal solve ended {}: {}", iteration,
                                                  centroidal::to_string(record.cen_status), record.cen_message));
    }
    if (cancelled(cancel_)) {
      result_.iterations.push_back(record);
      return stop(PlanStatus::Cancelled, fmt::format("cancelled after the centroidal solve of iteration {}", iteration));
    }
    std::optional<WbdStep> wbd;
    if (!guarded(iteration, "whole-body", [&] {
          if (options_.planner == PlannerKind::SrbmIk)
            wbd = ik_step(robot_, spec_, cen->reference, options_.wholebody);
          else
            wbd = wbd_step(robot_, spec_, cen->reference, options_.wholebody,
                           options_.warm_start_wholebody && wbd_ ? &wbd_->solution : nullptr, executor_);
        }))
      return false;
    record.wbd_ran = true;
    record.wbd_s = wbd->seconds;
    record.wbd_status = wbd->solution.solver.status;
    record.wbd_message = wbd->solution.solver.message;
    record.wbd_solver_iterations = wbd->solution.solver.iterations;
    const bool wbd_usable = options_.planner == PlannerKind::SrbmIk ? !wbd->trajectory.empty() : wbd->usable();
    if (!wbd->trajectory.empty()) record.residuals = residuals(*cen, *wbd);
    result_.iterations.push_back(record);
    if (!wbd->trajectory.empty()) result_.trajectory = wbd->trajectory;
    report(Progress::Stage::WholeBody, record);
    cen_ = std::move(cen);
    wbd_ = std::move(wbd);
    if (!wbd_usable)
      return stop(PlanStatus::Failed, fmt::format("iteration {}: the whole-body solve ended {} (gaps {:.2e}): {}",
                                                  iteration, wholebody::to_string(record.wbd_status),
                                                  wbd_->solution.solver.gap_norm, record.wbd_message));
    return true;
  }

  // Runs a solver step; an exception from inside a solver (not from the inputs, which are
  // checked before the loop) fails the plan instead of escaping it.
  template <typename Body>
  bool guarded(int iteration, const char* level, Body&& body) {
    try {
      body();
      return true;
    } catch (const std::exception& e) {
      return stop(PlanStatus::Failed, fmt::format("iteration {}: the {} solve threw: {}", iteration, level, e.what()));
    }
  }

  void keep_centroidal(const CenStep& cen) {
    if (cen.result.trajectory.knots.empty()) return;
    result_.centroidal = cen.result.trajectory;
    result_.centroidal_trajectory = cen.trajectory;
    result_.semi_axes.clear();
    for (const centroidal::CentroidalKnot& k : cen.result.trajectory.knots) result_.semi_axes.push_back(k.semi_axes);
  }

  void report(Progress::Stage stage, const IterationRecord& record) {
    if (!progress_) return;
    Progress p;
    p.stage = stage;
    p.max_iterations = setup_.policy.max_iterations;
    p.elapsed_s = clock_.seconds();
    p.record = record;
    progress_(p);
  }

  bool stop(PlanStatus status, std::string reason) {
    result_.status = status;
    result_.reason = std::move(reason);
    return false;
  }

  const model::Robot& robot_;
  const motion::MotionSpec& spec_;
  const ConsensusOptions& options_;
  const Setup setup_;
  const ProgressCallback& progress_;
  const std::atomic<bool>* cancel_;
  wholebody::Executor* executor_;
  const centroidal::CentroidalProblem problem_;
  const Stopwatch clock_;
  std::optional<CenStep> cen_;
  std::optional<WbdStep> wbd_;
  PlanResult result_;
};

}  // namespace

PlanResult plan(const model::Robot& robot, const motion::MotionSpec& spec, const ConsensusOptions& options,
                const ProgressCallback& progress, const std::atomic<bool>* cancel, wholebody::Executor* executor) {
  check_policy(options.policy);
  ensure(spec.robot == robot.config.robot, "motion '{}' is for robot '{}', the planner was given robot '{}'",
         spec.name, spec.robot, robot.config.robot);
  return Alternation(robot, spec, options, progress, cancel, executor).run();
}

}  // namespace mato::consensus
