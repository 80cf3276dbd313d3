#include "mato/consensus/alternation.hpp"

#include <fmt/format.h>

#include <optional>
#include <utility>

#include "mato/consensus/residuals.hpp"
#include "mato/motion/residuals.hpp"
#include "stopwatch.hpp"

namespace mato::consensus {

namespace {

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(); }

// The loop's state: the latest usable results of both levels and the PlanResult being built.
class Alternation {
 public:
  Alternation(const centroidal::CentroidalProblem& problem, const model::Robot& robot,
              const AlternationSettings& settings, WholeBodyLevel& wholebody,
              const ProgressCallback& progress, const std::atomic<bool>* cancel)
      : problem_(problem), robot_(robot), settings_(settings), wholebody_(wholebody),
        progress_(progress), cancel_(cancel) {}

  PlanResult run() {
    check_policy(settings_.policy);
    centroidal_options_for(settings_.centroidal, settings_.intermediate_centroidal,
                           true);  // fails before any solve
    for (int iteration = 1;; ++iteration) {
      if (!iterate(iteration)) break;
      const std::size_t n = result_.iterations.size();
      const motion::ConsensusResiduals* previous =
          n >= 2 ? &result_.iterations[n - 2].residuals : nullptr;
      if (!another_iteration(settings_.policy, iteration, result_.iterations.back().residuals,
                             previous)) {
        result_.status = PlanStatus::Done;
        break;
      }
    }
    return std::move(result_);
  }

 private:
  // One CEN + WBD iteration; false when the plan stops here (failed or cancelled).
  bool iterate(int iteration) {
    if (cancelled(cancel_))
      return stop(PlanStatus::Cancelled, fmt::format("cancelled before iteration {}", iteration));
    IterationRecord record;
    record.iteration = iteration;
    report(Progress::Stage::Starting, record);
    // With tolerances any iteration may be the last: only a fixed count says one is not.
    const bool continued =
        !settings_.policy.adaptive() && iteration < settings_.policy.max_iterations;
    centroidal::CentroidalOptions cen_options =
        centroidal_options_for(settings_.centroidal, settings_.intermediate_centroidal, continued);
    if (cancel_) cen_options.solver.keep_going = [c = cancel_] { return !cancelled(c); };
    std::optional<CenStep> cen;
    if (!guarded(iteration, "centroidal", [&] {
          cen = cen_step(problem_, cen_options, feedback_ ? &*feedback_ : nullptr,
                         settings_.warm_start_centroidal && cen_ ? &cen_->result : nullptr);
        }))
      return false;
    record.cen_s = cen->seconds;
    record.cen_status = cen->result.stats.status;
    record.cen_message = cen->result.stats.reason;
    record.cen_solver_iterations = cen->result.stats.iterations;
    keep_centroidal(*cen);
    report(Progress::Stage::Centroidal, record);
    if (record.cen_status == centroidal::SolveStatus::Cancelled)
      return stop(record, PlanStatus::Cancelled,
                  fmt::format("cancelled during the centroidal solve of iteration {}", iteration));
    if (!cen->usable())
      return stop(record, PlanStatus::Failed,
                  fmt::format("iteration {}: the centroidal solve ended {}: {}", iteration,
                              centroidal::to_string(record.cen_status), record.cen_message));
    if (cancelled(cancel_))
      return stop(record, PlanStatus::Cancelled,
                  fmt::format("cancelled after the centroidal solve of iteration {}", iteration));

    std::optional<WholeBodyOutcome> wbd;
    const WholeBodyTask task{iteration, continued};
    if (!guarded(iteration, "whole-body", [&] { wbd = wholebody_.solve(task, *cen); })) {
      result_.iterations.push_back(record);  // the CEN half of it
      return false;
    }
    record_wholebody_stats(*wbd, record);
    if (!wbd->returned) {
      if (wbd->cancelled)
        return stop(
            record, PlanStatus::Cancelled,
            fmt::format("cancelled during the whole-body solve of iteration {}", iteration));
      return stop(record, PlanStatus::Failed, wbd->reason);
    }
    record.wbd_ran = true;
    if (!wbd->trajectory.empty()) {
      try {
        record.residuals = iteration_residuals(*cen, wbd->trajectory, robot_);
      } catch (const std::exception& e) {  // e.g. an answer on another time grid
        return stop(record, PlanStatus::Failed,
                    fmt::format("iteration {}: the whole-body trajectory cannot be "
                                "compared with the centroidal one: {}",
                                iteration, e.what()));
      }
      result_.trajectory = std::move(wbd->trajectory);
    }
    result_.iterations.push_back(record);
    report(Progress::Stage::WholeBody, record);
    cen_ = std::move(cen);
    if (!wbd->usable) return stop(PlanStatus::Failed, wbd->reason);
    feedback_ = std::move(wbd->feedback);
    return true;
  }

  // Runs a solve; an exception from inside a solver (not from the inputs, which are checked
  // before the loop) fails the plan instead of escaping it.
  template <typename Body> bool guarded(int iteration, const char* level, Body&& body) {
    try {
      body();
      return true;
    } catch (const std::exception& e) {
      return stop(PlanStatus::Failed,
                  fmt::format("iteration {}: the {} solve threw: {}", iteration, level, e.what()));
    }
  }

  void keep_centroidal(const CenStep& cen) {
    if (cen.result.trajectory.knots.empty()) return;
    result_.centroidal = cen.result.trajectory;
    result_.centroidal_trajectory = cen.trajectory;
    result_.semi_axes.clear();
    for (const centroidal::CentroidalKnot& k : cen.result.trajectory.knots)
      result_.semi_axes.push_back(k.semi_axes);
  }

  void report(Progress::Stage stage, const IterationRecord& record) {
    if (!progress_) return;
    Progress p;
    p.stage = stage;
    p.max_iterations = settings_.policy.max_iterations;
    p.elapsed_s = clock_.seconds();
    p.record = record;
    progress_(p);
  }

  bool stop(PlanStatus status, std::string reason) {
    result_.status = status;
    result_.reason = std::move(reason);
    return false;
  }
  // Stops after an iteration that got this far: its record is kept.
  bool stop(const IterationRecord& record, PlanStatus status, std::string reason) {
    result_.iterations.push_back(record);
    return stop(status, std::move(reason));
  }

  const centroidal::CentroidalProblem& problem_;
  const model::Robot& robot_;
  const AlternationSettings& settings_;
  WholeBodyLevel& wholebody_;
  const ProgressCallback& progress_;
  const std::atomic<bool>* cancel_;
  const Stopwatch clock_;
  std::optional<CenStep> cen_;                              // the last usable CEN step
  std::optional<centroidal::WholeBodyReference> feedback_;  // the last usable WBD feedback
  PlanResult result_;
};

}  // namespace

void record_wholebody_stats(const WholeBodyOutcome& wbd, IterationRecord& record) {
  record.wbd_s = wbd.seconds;
  record.wbd_status = wbd.status;
  record.wbd_message = wbd.message;
  record.wbd_solver_iterations = wbd.solver_iterations;
}

AlternationSettings alternation_settings(const ConsensusOptions& options) {
  AlternationSettings s;
  s.centroidal = options.centroidal;
  s.policy = options.policy;
  s.warm_start_centroidal = options.warm_start_centroidal;
  s.intermediate_centroidal = options.intermediate_centroidal;
  if (options.planner == PlannerKind::SrbmIk) {
    s.centroidal.ellipsoid = false;  // a single rigid body with the constant I_crb(q0)
    s.policy = ConsensusPolicy::hierarchical();
  }
  return s;
}

PlanResult alternate(const centroidal::CentroidalProblem& problem, const model::Robot& robot,
                     const AlternationSettings& settings, WholeBodyLevel& wholebody,
                     const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  return Alternation(problem, robot, settings, wholebody, progress, cancel).run();
}

}  // namespace mato::consensus
