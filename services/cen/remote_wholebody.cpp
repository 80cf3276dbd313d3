#include "remote_wholebody.hpp"

#include <chrono>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "mato/dds/convert_consensus.hpp"

namespace mato::cen_service {

namespace {
constexpr Nanoseconds kPoll = 100'000'000;  // how often waits look at cancels and workers
}  // namespace

RemoteWholeBody::RemoteWholeBody(const PlanJob& job, const CenConfig& config, WorkerRoster& workers,
                                 AnswerBox& answers,
                                 dds::Writer<mato_msg_CentroidalReference>& references,
                                 WorkerCallback on_worker, WaitCallback on_wait)
    : job_(job), config_(config), workers_(workers), answers_(answers), references_(references),
      on_worker_(std::move(on_worker)), on_wait_(std::move(on_wait)) {}

consensus::WholeBodyOutcome RemoteWholeBody::solve(const consensus::WholeBodyTask& task,
                                                   const consensus::CenStep& cen) {
  const int iteration = task.iteration;
  consensus::WholeBodyOutcome out;
  const auto cancelled = [&] { return job_.cancel->load(); };
  on_worker_(worker_);

  const centroidal::SolverStats& cs = cen.result.stats;
  dds::CentroidalWork work;
  work.plan_id = job_.plan_id;
  work.iteration = static_cast<std::uint32_t>(iteration);
  work.planner = config_.planner;
  work.attempt = job_.attempt;
  work.continued = task.continued;
  work.stats = {cen.usable(), cs.iterations,           cs.solve_time,
                cs.objective, cs.constraint_violation, cs.ipopt_message};
  work.spec = job_.spec;
  work.planner_kind = consensus::to_string(job_.choice.planner);  // what the worker runs
  work.weights = consensus::to_string(job_.choice.weights);
  work.reference = cen.reference;
  const AnswerBox::Key key{work.plan_id, work.attempt, work.iteration};

  // A worker: the previous iteration's if it is free, else any; again after a decline (the
  // worker was taken by another planner meanwhile), within the same worker_wait.
  const Nanoseconds wait_until = monotonic_ns() + to_nanoseconds(config_.worker_wait);
  std::optional<dds::WholeBodyAnswer> answer;
  while (!answer) {
    std::optional<std::string> chosen;
    std::string waiting_for;  // the reason last told on_wait_
    while (!(chosen = workers_.pick(worker_, job_.plan_id, monotonic_ns()))) {
      if (cancelled()) {
        out.cancelled = true;
        return out;
      }
      // A worker may still join (or free itself): the plan waits, and its status says why.
      const std::string why = workers_.why_none_free(monotonic_ns());
      if (why != waiting_for && on_wait_) on_wait_(why);
      waiting_for = why;
      if (monotonic_ns() >= wait_until) {
        out.reason = fmt::format(
            "iteration {}: no mato-wbd worker was free within {} s ({}; is mato-wbd running on "
            "this DDS domain?)",
            iteration, config_.worker_wait, why);
        return out;
      }
      std::this_thread::sleep_for(std::chrono::nanoseconds(kPoll / 2));
    }
    worker_ = *chosen;
    on_worker_(worker_);
    work.worker = worker_;
    answers_.expect(key);
    {
      dds::Sample<mato_msg_CentroidalReference> msg = dds::to_msg(work);
      references_.publish(msg);
    }
    sent_iterations_ = work.iteration;
    const Nanoseconds sent = monotonic_ns();
    spdlog::info("mato-cen: plan {} iteration {}: CEN {:.2f} s, reference sent to '{}'",
                 job_.plan_id, iteration, cen.seconds, worker_);

    while (!answer) {
      answer = answers_.wait(key, kPoll);
      if (answer && answer->worker != worker_) {  // a worker asked before, answering late
        answer.reset();
        continue;
      }
      if (answer) break;
      const Nanoseconds now = monotonic_ns();
      if (cancelled()) {
        out.cancelled = true;
        return out;
      }
      if (auto why = workers_.dead(worker_, now)) {
        out.reason = fmt::format("iteration {}: {} during the whole-body solve", iteration, *why);
        return out;
      }
      if (now - sent > to_nanoseconds(config_.wbd_timeout)) {
        out.reason = fmt::format("iteration {}: no whole-body answer from '{}' within {} s",
                                 iteration, worker_, config_.wbd_timeout);
        return out;
      }
    }
    if (answer->declined) {
      spdlog::info(
          "mato-cen: plan {} iteration {}: '{}' is busy with another planner; asking another worker",
          job_.plan_id, iteration, worker_);
      workers_.mark_busy(worker_);
      worker_.clear();
      answer.reset();
    } else {
      workers_.answered(worker_, job_.plan_id, work.iteration);
      spdlog::info("mato-cen: plan {} iteration {}: WBD {:.2f} s on '{}' (answer after {:.2f} s)",
                   job_.plan_id, iteration, answer->stats.solve_time_s, worker_,
                   to_seconds(monotonic_ns() - sent));
    }
  }
  if (!answer->usable && cancelled()) {  // the worker heard the plan's cancel too and stopped
    out.cancelled = true;
    out.reason = answer->reason;
    out.seconds = answer->stats.solve_time_s;
    out.message = answer->stats.message;
    out.solver_iterations = answer->stats.solver_iterations;
    return out;
  }
  out.returned = !answer->trajectory.empty() || answer->usable;  // else it could not solve at all
  out.usable = answer->usable;
  out.reason = answer->reason;
  out.seconds = answer->stats.solve_time_s;
  out.message = answer->stats.message;
  out.solver_iterations = answer->stats.solver_iterations;
  out.trajectory = std::move(answer->trajectory);
  out.trajectory.robot = job_.spec.robot;  // names do not travel (the receiver knows the spec)
  out.trajectory.motion = job_.spec.name;
  out.feedback = std::move(answer->feedback);
  return out;
}

void RemoteWholeBody::dispose_references() {
  for (std::uint32_t i = 1; i <= sent_iterations_; ++i) {
    dds::Sample<mato_msg_CentroidalReference> key;
    key->plan_id = job_.plan_id;
    key->iteration = i;
    references_.dispose(key.get());
    references_.unregister(key.get());  // not kept for late joiners
  }
}

}  // namespace mato::cen_service
