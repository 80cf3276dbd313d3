#include "wbd_worker.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <spdlog/spdlog.h>

#include "mato/consensus/exchange.hpp"
#include "mato/consensus/srbm_ik.hpp"
#include "mato/consensus/wbd_step.hpp"
#include "mato/core/clock.hpp"

namespace mato::wbd_service {

namespace {
// Answers kept published (latched) per worker; older ones are disposed so that a long-running
// worker does not hold every trajectory it ever computed.
constexpr std::size_t kPublishedAnswers = 16;
// (plan, iteration) pairs remembered to ignore replays of references already taken.
constexpr std::size_t kRememberedKeys = 4096;
// References of a planner not heard yet, held for its heartbeat: more than a planner sends at once.
constexpr std::size_t kParkedReferences = 16;
constexpr Nanoseconds kParkTime = 5'000'000'000;  // discovery takes well under a second
}  // namespace

WbdWorker::WbdWorker(const WorkerConfig& config, dds::Participant& participant)
    : config_(config),
      name_(config.worker.empty() ? planning::default_process_name() : config.worker),
      robots_(config.robots_dir),
      pool_(config.threads > 1 ? std::make_unique<ocp::ThreadPool>(config.threads) : nullptr),
      participant_(participant), reference_reader_(participant, dds::topics::centroidal_reference),
      cancel_reader_(participant, dds::topics::plan_cancel),
      planner_reader_(participant, dds::topics::planner_status),
      gate_(kParkedReferences, kParkTime),
      answer_writer_(participant, dds::topics::wholebody_reference),
      status_writer_(participant, dds::topics::worker_status) {
  spdlog::info(
      "mato-wbd: worker '{}' on domain {}, robots in {}, {} thread(s), FDDP budget {} ({} when continued)",
      name_, participant.domain_id(), robots_.directory(), config_.threads,
      config_.consensus.wholebody.fddp.max_iterations,
      consensus::wholebody_options_for(config_.consensus, true).fddp.max_iterations);
  solver_ = std::thread([this] { solver_main(); });
}

WbdWorker::~WbdWorker() {
  {
    std::lock_guard lock(mutex_);
    running_ = false;
  }
  wake_.notify_all();
  if (solver_.joinable()) solver_.join();
}

// ---------------------------------------------------------------------------------------------
// DDS thread

int WbdWorker::run(const dds::SignalStop& stop, SystemdNotifier& notifier, bool& abandoned) {
  dds::WaitSet waitset(participant_);
  waitset.on_data(reference_reader_, [this] { take_references(); });
  waitset.on_data(cancel_reader_, [this] { take_cancels(); });
  waitset.on_data(planner_reader_, [this] { take_planners(); });
  waitset.stop_when(stop.guard());
  const Nanoseconds period = to_nanoseconds(config_.heartbeat_period);
  Nanoseconds next_heartbeat = 0;
  publish_status();
  notifier.ready(fmt::format("worker {} idle", name_));
  while (!stop.requested()) {
    try {
      waitset.dispatch(std::min<Nanoseconds>(period, 100'000'000));
      const Nanoseconds now = monotonic_ns();
      if (gate_.parked() > 0) pass(gate_.release(now), now);
      bool changed = false;
      {
        std::lock_guard lock(mutex_);
        changed = std::exchange(status_changed_, false);
      }
      if (changed || now >= next_heartbeat) {
        publish_status();
        next_heartbeat = now + period;
      }
      notifier.watchdog();
    } catch (const std::exception& e) {  // a bad sample or a DDS hiccup never ends the worker
      spdlog::error("mato-wbd: {}", e.what());
    }
  }
  notifier.stopping();
  publish_status(true);
  status_writer_.wait_for_acks(1'000'000'000);
  std::lock_guard lock(mutex_);
  abandoned = current_ != Key{0, 0, 0};
  if (abandoned)
    spdlog::warn("mato-wbd: stopping during the solve of plan {} iteration {}: abandoned",
                 std::get<0>(current_), std::get<2>(current_));
  return 0;
}

void WbdWorker::take_references() {
  const Nanoseconds now = monotonic_ns();
  for (auto& r : reference_reader_.take(8)) {
    if (!r.meta.instance_alive) continue;
    const mato_msg_CentroidalReference& msg = r.data.get();
    // Only the worker field is read before validation: it decides whether this is ours at all.
    if (std::memchr(msg.worker, '\0', sizeof msg.worker) == nullptr ||
        dds::text_of(msg.worker) != name_)
      continue;
    std::string planner = std::memchr(msg.planner, '\0', sizeof msg.planner)
                              ? std::string(dds::text_of(msg.planner))
                              : "";
    std::string from = senders_.participant(reference_reader_, r.meta.publication);
    pass(gate_.offer({std::move(r), std::move(planner), std::move(from)}, now), now);
  }
}

void WbdWorker::take_planners() {
  const Nanoseconds now = monotonic_ns();
  for (auto& r : planner_reader_.take_valid(32)) {
    if (!r.meta.instance_alive) continue;  // a planner gone is noticed by its silence
    const std::string from = senders_.participant(planner_reader_, r.meta.publication);
    if (auto why = gate_.heard(r.data.get(), from, now)) refusals_.refused(*why, now);
  }
  if (gate_.parked() > 0) pass(gate_.release(now), now);
}

void WbdWorker::pass(PlannerGate::Outcome outcome, Nanoseconds now) {
  for (const std::string& why : outcome.refused) refusals_.refused(why, now);
  for (const PlannerGate::Reference& reference : outcome.serve)
    accept(reference.sample.data.get(), reference.planner);
}

void WbdWorker::accept(const mato_msg_CentroidalReference& msg, const std::string& planner) {
  const Key key{msg.plan_id, msg.attempt, msg.iteration};
  bool busy = false;
  {
    std::lock_guard lock(mutex_);
    if (accepted_.contains(key)) return;  // a replay of one already taken
    busy = busy_for(planner);
  }
  if (busy) {
    decline(msg, planner);
    return;
  }
  Job job{key, planner, std::nullopt, {}, {}};
  try {
    job.work = dds::from_msg(msg);
    job.choice = service::planner_choice(job.work->planner_kind, job.work->weights);
  } catch (const std::exception& e) {
    job.refusal = fmt::format("iteration {}: mato-wbd '{}' refused the centroidal reference: {}",
                              msg.iteration, name_, e.what());
    spdlog::warn("mato-wbd: plan {}: {}", msg.plan_id, job.refusal);
  }
  std::lock_guard lock(mutex_);
  if (!accepted_.insert(key).second) return;  // a replay of one already taken
  if (accepted_.size() > kRememberedKeys) accepted_.erase(accepted_.begin());
  jobs_.push_back(std::move(job));
  status_changed_ = true;
  wake_.notify_one();
}

void WbdWorker::take_cancels() {
  // Only what is here when the cancel arrives is stopped: the topic is latched, so a worker
  // started later hears old cancels too, and those must not touch a plan id used again.
  for (auto& r : cancel_reader_.take_valid(16)) {
    if (!r.meta.instance_alive) continue;
    const std::uint64_t id = r.data->plan_id;
    std::string reason(dds::text_of(r.data->reason));
    if (reason.empty()) reason = "cancelled on request";
    std::lock_guard lock(mutex_);
    const auto queued =
        std::erase_if(jobs_, [&](const Job& j) { return std::get<0>(j.key) == id; });
    if (queued > 0) {
      spdlog::info("mato-wbd: plan {} cancelled: {} queued reference(s) dropped", id, queued);
      status_changed_ = true;
    }
    if (std::get<0>(current_) == id && !cancel_current_.load()) {
      cancel_reason_ = reason;
      cancel_current_.store(true);
      spdlog::info(
          "mato-wbd: plan {} cancelled during the solve of iteration {}: it stops after this FDDP "
          "iteration",
          id, std::get<2>(current_));
    }
  }
}

bool WbdWorker::busy_for(const std::string& planner) const {
  if (current_ != Key{0, 0, 0} && current_planner_ != planner) return true;
  return std::any_of(jobs_.begin(), jobs_.end(),
                     [&](const Job& j) { return j.planner != planner; });
}

void WbdWorker::decline(const mato_msg_CentroidalReference& msg, const std::string& planner) {
  // Not remembered in accepted_: the same planner may send it again once this worker is free.
  spdlog::info(
      "mato-wbd: plan {} iteration {} from '{}' declined: busy with another planner's work",
      msg.plan_id, msg.iteration, planner);
  dds::WholeBodyAnswer answer;
  answer.plan_id = msg.plan_id;
  answer.iteration = std::max<std::uint32_t>(msg.iteration, 1);
  answer.attempt = msg.attempt;
  answer.worker = name_;
  answer.declined = true;
  answer.reason = fmt::format("iteration {}: mato-wbd '{}' is busy with another planner's work",
                              answer.iteration, name_);
  publish_answer(answer);
}

void WbdWorker::publish_status(bool stopping) {
  dds::Sample<mato_msg_WorkerStatus> msg;
  dds::assign(msg->worker, name_, "WorkerStatus.worker");
  msg->heartbeat_period_s = config_.heartbeat_period;
  {
    std::lock_guard lock(mutex_);
    const bool busy = current_ != Key{0, 0, 0} || !jobs_.empty();
    msg->state = stopping ? mato_msg_WORKER_STOPPING
                 : busy   ? mato_msg_WORKER_BUSY
                          : mato_msg_WORKER_IDLE;
    const Key shown = current_ != Key{0, 0, 0} ? current_
                      : jobs_.empty()          ? Key{0, 0, 0}
                                               : jobs_.front().key;
    msg->plan_id = std::get<0>(shown);
    msg->iteration = std::get<2>(shown);
    msg->solved = solved_;
  }
  status_writer_.publish(msg);
}

// ---------------------------------------------------------------------------------------------
// Solver thread

void WbdWorker::solver_main() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return !running_ || !jobs_.empty(); });
      if (!running_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
      current_ = job.key;
      current_planner_ = job.planner;
      cancel_current_.store(false);
      cancel_reason_.clear();
      status_changed_ = true;
    }
    dds::WholeBodyAnswer answer;
    if (job.work) {
      answer = solve(*job.work, job.choice);
    } else {
      answer.plan_id = std::get<0>(job.key);
      answer.iteration = std::max<std::uint32_t>(std::get<2>(job.key), 1);
      answer.attempt = std::get<1>(job.key);
      answer.reason = job.refusal;
    }
    answer.worker = name_;
    try {
      publish_answer(answer);
    } catch (const std::exception& e) {  // mato-cen must still hear that this iteration failed
      spdlog::error("mato-wbd: plan {} iteration {}: could not send the answer: {}", answer.plan_id,
                    answer.iteration, e.what());
      dds::WholeBodyAnswer failure;
      failure.plan_id = answer.plan_id;
      failure.iteration = answer.iteration;
      failure.attempt = answer.attempt;
      failure.worker = name_;
      failure.reason = fmt::format("iteration {}: mato-wbd '{}' could not send its answer: {}",
                                   answer.iteration, name_, e.what());
      try {
        publish_answer(failure);
      } catch (const std::exception& again) {
        spdlog::error("mato-wbd: {}", again.what());
      }
    }
    std::lock_guard lock(mutex_);
    current_ = {0, 0, 0};
    current_planner_.clear();
    ++solved_;
    status_changed_ = true;
  }
}

dds::WholeBodyAnswer WbdWorker::solve(const dds::CentroidalWork& work,
                                      const service::PlannerChoice& choice) {
  dds::WholeBodyAnswer answer;
  answer.plan_id = work.plan_id;
  answer.iteration = work.iteration;
  answer.attempt = work.attempt;
  // The warm start: the previous iteration of the same attempt (a moved plan starts afresh).
  const wholebody::WholeBodySolution* previous = nullptr;
  if (auto it = previous_.find(work.plan_id); it != previous_.end() &&
                                              it->second.attempt == work.attempt &&
                                              it->second.iteration + 1 == work.iteration)
    previous = &it->second.solution;
  spdlog::info("mato-wbd: plan {} ('{}') iteration {}: solving {} knots{}", work.plan_id,
               work.spec.name, work.iteration, work.reference.knots.size(),
               previous ? " from the previous solution" : "");
  try {
    const model::Robot& robot = robots_.get(work.spec.robot);
    const consensus::WholeBodyTask task{static_cast<int>(work.iteration), work.continued};
    consensus::ConsensusOptions options = config_.consensus;  // with the cancel check of this job
    options.planner = choice.planner;
    options.weights = choice.weights;
    options.wholebody.fddp.on_iteration = [this](const ocp::IterationLog&) {
      return !cancel_current_.load();
    };
    const bool ik = choice.planner == consensus::PlannerKind::SrbmIk;
    consensus::WbdStep step =
        ik ? consensus::ik_step(robot, work.spec, work.reference, options.wholebody)
           : consensus::wbd_iteration(robot, work.spec, work.reference, options, task,
                                      config_.consensus.warm_start_wholebody ? previous : nullptr,
                                      pool_.get());
    // The IK fit is the plan itself (plan()'s SRBM+IK): usable whenever it has a trajectory.
    if (ik && !step.trajectory.empty())
      step.feedback = consensus::centroidal_feedback(step.trajectory, robot, work.spec);
    const ocp::SolveResult& s = step.solution.solver;
    if (s.status == ocp::SolveStatus::Cancelled) {
      // mato-cen stopped waiting when it heard the same cancel; the answer only closes the job.
      std::string reason;
      {
        std::lock_guard lock(mutex_);
        reason = cancel_reason_;
      }
      answer.stats = {false, s.iterations, step.seconds, s.cost, s.gap_norm, s.message};
      answer.reason =
          fmt::format("iteration {}: {}; mato-wbd '{}' stopped the whole-body solve: {}",
                      work.iteration, reason, name_, s.message);
      spdlog::info("mato-wbd: plan {} iteration {}: {} after {} FDDP iterations, {:.2f} s",
                   work.plan_id, work.iteration, ocp::to_string(s.status), s.iterations,
                   step.seconds);
      return answer;
    }
    answer.usable = ik ? !step.trajectory.empty() : step.usable();
    answer.stats = {s.solved(), s.iterations, step.seconds, s.cost, s.gap_norm, s.message};
    if (!answer.usable) answer.reason = step.failure(static_cast<int>(work.iteration));
    answer.trajectory = std::move(step.trajectory);
    answer.feedback = std::move(step.feedback);
    spdlog::info("mato-wbd: plan {} iteration {}: {} after {} FDDP iterations, {:.2f} s",
                 work.plan_id, work.iteration, ocp::to_string(s.status), s.iterations,
                 step.seconds);
    if (config_.warm_start_plans > 0) {
      if (!previous_.contains(work.plan_id)) previous_order_.push_back(work.plan_id);
      previous_[work.plan_id] = {work.attempt, work.iteration, std::move(step.solution)};
      while (previous_order_.size() > static_cast<std::size_t>(config_.warm_start_plans)) {
        previous_.erase(previous_order_.front());
        previous_order_.pop_front();
      }
    }
  } catch (const std::exception& e) {
    answer = {};
    answer.plan_id = work.plan_id;
    answer.iteration = work.iteration;
    answer.attempt = work.attempt;
    answer.reason =
        fmt::format("iteration {}: the whole-body solve threw: {}", work.iteration, e.what());
    spdlog::warn("mato-wbd: plan {}: {}", work.plan_id, answer.reason);
  }
  return answer;
}

void WbdWorker::publish_answer(const dds::WholeBodyAnswer& answer) {
  dds::Sample<mato_msg_WholeBodyReference> msg = dds::to_msg(answer);
  std::lock_guard lock(answer_mutex_);
  answer_writer_.publish(msg);
  answered_.push_back({answer.plan_id, answer.iteration});
  while (answered_.size() > kPublishedAnswers) {
    dds::Sample<mato_msg_WholeBodyReference> key;
    key->plan_id = answered_.front().first;
    key->iteration = answered_.front().second;
    answer_writer_.dispose(key.get());
    answer_writer_.unregister(key.get());  // forgotten, not kept for late joiners
    answered_.pop_front();
  }
}

}  // namespace mato::wbd_service
