#include "cen_service.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>

#include <spdlog/spdlog.h>

#include "mato/centroidal/problem.hpp"
#include "mato/consensus/alternation.hpp"
#include "mato/consensus/options.hpp"
#include "mato/consensus/wbd_only.hpp"
#include "mato/dds/convert_consensus.hpp"
#include "mato/dds/origin.hpp"
#include "mato/dds/plan_wait.hpp"
#include "remote_wholebody.hpp"
#include "request_limits.hpp"

namespace mato::cen_service {

namespace {

constexpr Nanoseconds kPoll = 100'000'000;  // how often waits look at cancels and workers

const char* state_name(mato_msg_PlanState state) {
  switch (state) {
    case mato_msg_PLAN_QUEUED: return "queued";
    case mato_msg_PLAN_RUNNING: return "running";
    case mato_msg_PLAN_CONVERGED: return "converged";
    case mato_msg_PLAN_NOT_CONVERGED: return "done (iterations used up)";
    case mato_msg_PLAN_FAILED: return "failed";
    case mato_msg_PLAN_CANCELLED: return "cancelled";
  }
  return "?";
}

std::string cut(std::string text, std::size_t n = 255) {
  if (text.size() > n) text.resize(n);
  return text;
}

CenConfig named(CenConfig config) {
  if (config.planner.empty()) config.planner = planning::default_process_name();
  return config;
}

}  // namespace

CenService::CenService(const CenConfig& config, dds::Participant& participant)
    : config_(named(config)), participant_(participant), robots_(config.robots_dir),
      motions_(config.motions_dir, config.robots_dir),
      request_reader_(participant, dds::topics::plan_request),
      cancel_reader_(participant, dds::topics::plan_cancel),
      worker_reader_(participant, dds::topics::worker_status),
      answer_reader_(participant, dds::topics::wholebody_reference),
      reference_writer_(participant, dds::topics::centroidal_reference),
      trajectory_writer_(participant, dds::topics::trajectory), fleet_(config_, participant),
      status_(participant, config_.planner), book_(static_cast<std::size_t>(config.max_queue),
                                                   static_cast<std::size_t>(config.client_queue)),
      workers_(to_nanoseconds(config.worker_timeout)) {
  spdlog::info(
      "mato-cen: planner '{}' on domain {}, robots in {}, motions by name from {}, worker timeout {} s, "
      "worker wait {} s, planner timeout {} s, claim window {} s",
      config_.planner, participant.domain_id(), robots_.directory(),
      config_.motions_dir.empty() ? "nowhere" : config_.motions_dir, config_.worker_timeout,
      config_.worker_wait, config_.planner_timeout, config_.claim_window);
  if (config_.motions_dir.empty())
    spdlog::warn(
        "mato-cen: no motions directory (--motions or `motions:`): a request that names a motion "
        "instead of carrying it is refused");
  planner_ = std::thread([this] { planner_main(); });
}

CenService::~CenService() {
  running_ = false;
  book_.close();
  if (planner_.joinable()) planner_.join();
}

// ---------------------------------------------------------------------------------------------
// DDS thread

int CenService::run(const dds::SignalStop& stop, SystemdNotifier& notifier, bool& abandoned) {
  dds::WaitSet waitset(participant_);
  waitset.on_data(request_reader_, [this] { take_requests(); });
  waitset.on_data(cancel_reader_, [this] { take_cancels(); });
  waitset.on_data(worker_reader_, [this] { take_workers(); });
  waitset.on_data(answer_reader_, [this] { take_answers(); });
  waitset.on_data(fleet_.planner_reader(), [this] { fleet_.take_planners(monotonic_ns()); });
  waitset.on_data(fleet_.claim_reader(), [this] { fleet_.take_claims(monotonic_ns()); });
  waitset.stop_when(stop.guard());
  const Nanoseconds status_period = to_nanoseconds(config_.status_period);
  Nanoseconds next_status = monotonic_ns() + status_period;
  notifier.ready("serving plan requests");
  while (!stop.requested()) {
    try {
      waitset.dispatch(std::min(status_period, kPoll));
      const Nanoseconds now = monotonic_ns();
      const std::vector<std::uint64_t> owned = book_.owned();
      apply(fleet_.tick(now, book_.held(), owned));
      const bool running = book_.running().has_value();
      fleet_.heartbeat(now, static_cast<std::uint32_t>(owned.size()) - (running ? 1 : 0),
                       running ? 1 : 0);
      if (now >= next_status) {
        status_.refresh(now);
        next_status = now + status_period;
      }
      notifier.watchdog();
    } catch (const std::exception& e) {  // a bad sample or a DDS hiccup never ends the service
      spdlog::error("mato-cen: {}", e.what());
    }
  }
  notifier.stopping();
  running_ = false;
  book_.close();
  // With another planner alive the plans move to it (it sees this one STOPPING); alone, the
  // running plan is cancelled.
  const bool hand_over = fleet_.others_alive(monotonic_ns()) > 0;
  try {
    fleet_.heartbeat(monotonic_ns(), 0, 0, true);
  } catch (const std::exception& e) {
    spdlog::error("mato-cen: {}", e.what());
  }
  if (const auto id = book_.running()) {
    if (hand_over) {
      status_.silence(*id);
      book_.lose(*id);
      spdlog::info("mato-cen: stopping; plan {} moves to another mato-cen", *id);
    } else {
      book_.cancel(*id, "mato-cen is shutting down");
    }
  }
  // The planner stops at its next check: within kPoll while waiting for a worker, after the
  // Ipopt iteration in progress during a CEN solve (SolverSettings::keep_going).
  for (int i = 0; i < 20 && book_.running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  abandoned = solving_.load() && book_.running().has_value();
  if (abandoned) spdlog::warn("mato-cen: stopping during a centroidal solve: abandoned");
  return 0;
}

void CenService::refuse(std::uint64_t plan_id, const std::string& motion, const std::string& reason,
                        const Fleet::Won& won) {
  spdlog::warn("mato-cen: plan {} refused: {}", plan_id, reason);
  PlanProgress p;
  p.state = mato_msg_PLAN_FAILED;
  p.motion = motion;
  p.error = cut(reason);
  p.attempt = won.attempt;
  p.note = cut(won.note);
  status_.publish(plan_id, p);
  retire(plan_id);
}

void CenService::take_requests() {
  for (auto& r : request_reader_.take(16)) {
    if (!r.meta.instance_alive) continue;
    const mato_msg_PlanRequest& msg = r.data.get();
    const std::uint64_t id = msg.plan_id;
    if (book_.known(id)) {
      spdlog::info("mato-cen: plan {} requested again: ignored (a plan id is planned once)", id);
      continue;
    }
    // Checked here, refused by whichever planner the claim gives it to (it bids as unable).
    HeldRequest held;
    held.motion = std::memchr(msg.motion, '\0', sizeof msg.motion)
                      ? std::string(dds::text_of(msg.motion))
                      : "";
    held.client = dds::writer_participant(request_reader_, r.meta.publication).value_or("");
    const RequestLimits limits{config_.max_iterations, config_.max_knots};
    std::optional<std::string> bad_choice;
    try {
      held.choice = service::planner_choice(msg);
    } catch (const std::exception& e) {
      bad_choice = fmt::format("invalid request: {}", e.what());
    }
    if (bad_choice) {
      held.refusal = *bad_choice;
    } else if (auto over =
                   requested_iterations_over_limit(msg.options.consensus_iterations, limits)) {
      held.refusal = *over;
    } else if (planning::names_a_motion(msg)) {
      try {
        held.spec = motions_.load(msg);
      } catch (const std::exception& e) {
        held.refusal = e.what();
      }
    } else {
      try {
        held.spec = dds::from_msg(msg);  // validates: NaN, ranges, schedule, ...
      } catch (const std::exception& e) {
        held.refusal = fmt::format("invalid request: {}", e.what());
      }
    }
    if (held.spec && !robots_.known(held.spec->robot)) {
      held.refusal = robots_.unknown_robot_reason(held.spec->robot);
      held.spec.reset();
    }
    if (held.spec) {
      if (auto over = spec_over_limits(*held.spec, limits)) {
        held.refusal = *over;
        held.spec.reset();
      }
    }
    book_.hold(id, std::move(held));
  }
}

void CenService::apply(const Fleet::Decisions& decisions) {
  for (const Fleet::Won& won : decisions.won) take_over(won);
  for (std::uint64_t id : decisions.lost) {
    status_.silence(id);
    book_.lose(id);
  }
  for (std::uint64_t id : decisions.finished_elsewhere) book_.release_held(id);
  if (!decisions.won.empty() || !decisions.lost.empty()) publish_queue();
}

void CenService::take_over(const Fleet::Won& won) {
  const std::uint64_t id = won.plan_id;
  std::optional<HeldRequest> held = book_.take_held(id);
  if (!held) return;  // not heard here (cannot happen: only held plans are bid for)
  if (!held->spec) return refuse(id, held->motion, held->refusal, won);
  if (held->cancelled) {
    spdlog::info("mato-cen: plan {} was cancelled before it was claimed", id);
    PlanProgress p;
    p.state = mato_msg_PLAN_CANCELLED;
    p.motion = held->motion;
    p.error = cut(*held->cancelled);
    p.attempt = won.attempt;
    p.note = cut(won.note);
    status_.publish(id, p);
    return retire(id);
  }
  switch (
      book_.admit(id, std::move(*held->spec), held->client, won.attempt, won.note, held->choice)) {
    case PlanBook::Admission::Queued:
      spdlog::info("mato-cen: plan {} ('{}') queued{}{}", id, held->motion,
                   won.note.empty() ? "" : ": ", won.note);
      break;
    case PlanBook::Admission::QueueFull:
      refuse(id, held->motion,
             fmt::format("the queue is full ({} plans waiting)", config_.max_queue), won);
      break;
    case PlanBook::Admission::ClientShareFull:
      refuse(
          id, held->motion,
          fmt::format(
              "client {} has {} plans waiting already, its share of the queue (mato-cen client_queue)",
              held->client.empty() ? "(writer gone)" : held->client, config_.client_queue),
          won);
      break;
  }
}

void CenService::publish_queue() {
  const std::vector<QueuedPlan> queued = book_.queued();
  for (std::size_t i = 0; i < queued.size(); ++i) {
    PlanProgress p;
    p.state = mato_msg_PLAN_QUEUED;
    p.queue_position = static_cast<std::uint32_t>(i);
    p.attempt = queued[i].attempt;
    p.note = cut(queued[i].note);
    status_.publish_queued(queued[i].plan_id, p);
  }
}

void CenService::take_cancels() {
  for (auto& r : cancel_reader_.take_valid(16)) {
    if (!r.meta.instance_alive) continue;
    const std::uint64_t id = r.data->plan_id;
    std::string reason(dds::text_of(r.data->reason));
    if (reason.empty()) reason = "cancelled on request";
    const std::vector<QueuedPlan> queued = book_.queued();  // the attempt and note of a dropped one
    const auto queued_plan = std::find_if(queued.begin(), queued.end(),
                                          [&](const QueuedPlan& q) { return q.plan_id == id; });
    switch (book_.cancel(id, reason)) {
      case PlanBook::Cancellation::Dropped: {
        spdlog::info("mato-cen: queued plan {} cancelled", id);
        PlanProgress p;
        p.state = mato_msg_PLAN_CANCELLED;
        p.error = cut(reason);
        if (queued_plan != queued.end()) {
          p.attempt = queued_plan->attempt;
          p.note = cut(queued_plan->note);
        }
        status_.publish(id, p);
        retire(id);
        publish_queue();
        break;
      }
      case PlanBook::Cancellation::Signalled:
        spdlog::info(
            "mato-cen: running plan {} cancelled; its solve stops after the solver iteration in progress",
            id);
        break;
      case PlanBook::Cancellation::Held:  // its owner (maybe this planner, later) ends it
      case PlanBook::Cancellation::NotActive: break;
    }
  }
}

void CenService::take_workers() {
  const Nanoseconds now = monotonic_ns();
  for (auto& r : worker_reader_.take_valid(32)) {
    if (!r.meta.instance_alive) continue;
    const std::string from = senders_.participant(worker_reader_, r.meta.publication);
    if (auto why = workers_.heard(r.data.get(), from, now)) refusals_.refused(*why, now);
  }
}

void CenService::take_answers() {
  const Nanoseconds now = monotonic_ns();
  for (auto& r : answer_reader_.take(8)) {
    if (!r.meta.instance_alive) continue;
    const mato_msg_WholeBodyReference& msg = r.data.get();
    // Only the worker's own participant may answer in its name: anyone else could end a plan's
    // iteration, or hand mato-cen a trajectory of its making, on an unsecured domain.
    const std::string worker = std::memchr(msg.worker, '\0', sizeof msg.worker)
                                   ? std::string(dds::text_of(msg.worker))
                                   : "";
    const std::string from = senders_.participant(answer_reader_, r.meta.publication);
    if (!workers_.speaks_for(worker, from)) {
      refusals_.refused(
          fmt::format(
              "a whole-body answer to plan {} iteration {} naming mato-wbd '{}' from participant "
              "{}, which does not heartbeat that worker: refused",
              msg.plan_id, msg.iteration, worker, short_guid(from)),
          now);
      continue;
    }
    try {
      answers_.post(dds::from_msg(msg));
    } catch (const std::exception& e) {  // a bad answer fails its iteration rather than hang it
      dds::WholeBodyAnswer failed;
      failed.plan_id = msg.plan_id;
      failed.iteration = msg.iteration;
      failed.reason = fmt::format("iteration {}: the whole-body answer was malformed: {}",
                                  msg.iteration, e.what());
      spdlog::warn("mato-cen: plan {}: {}", msg.plan_id, failed.reason);
      answers_.post(std::move(failed));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Planner thread

void CenService::planner_main() {
  while (running_) {
    std::optional<PlanJob> job = book_.next(std::chrono::milliseconds(200));
    if (!job) continue;
    publish_queue();
    try {
      run_plan(*job);
    } catch (const std::exception& e) {  // never leaves a plan RUNNING for ever
      PlanProgress p;
      p.state = mato_msg_PLAN_FAILED;
      p.motion = job->spec.name;
      p.error = cut(fmt::format("mato-cen: {}", e.what()));
      p.attempt = job->attempt;
      p.note = cut(job->note);
      status_.finished(job->plan_id, p);
      spdlog::error("mato-cen: plan {}: {}", job->plan_id, e.what());
    }
    book_.finish(job->plan_id);
    if (job->lost->load()) {  // another planner owns it: its status and claim are not ours to end
      spdlog::info("mato-cen: plan {} given up to another mato-cen", job->plan_id);
      continue;
    }
    retire(job->plan_id);
  }
}

void CenService::run_plan(const PlanJob& job) {
  const std::uint64_t id = job.plan_id;
  const motion::MotionSpec& spec = job.spec;
  const Nanoseconds started = monotonic_ns();
  consensus::ConsensusOptions options;
  options.planner = job.choice.planner;
  options.weights = job.choice.weights;  // applied by the worker (it reads them in the reference)
  options.policy = config_.tolerances ? consensus::ConsensusPolicy::until(
                                            *config_.tolerances, spec.options.consensus_iterations)
                                      : consensus::ConsensusPolicy::from_spec(spec);
  const bool wbd_only = options.planner == consensus::PlannerKind::WbdOnly;
  if (wbd_only) options.policy = consensus::ConsensusPolicy::hierarchical();  // one solve
  const consensus::AlternationSettings settings = consensus::alternation_settings(options);
  PlanProgress p;
  p.state = mato_msg_PLAN_RUNNING;
  p.motion = spec.name;
  p.attempt = job.attempt;
  p.note = cut(job.note);
  p.max_iterations = static_cast<std::uint32_t>(settings.policy.max_iterations);
  const double solves = 2.0 * settings.policy.max_iterations;

  RemoteWholeBody wholebody(
      job, config_, workers_, answers_, reference_writer_,
      [&](const std::string& worker) {
        p.phase = mato_msg_PLAN_PHASE_WHOLEBODY;
        p.worker = worker;
        p.error.clear();
        status_.running(id, p, started);
      },
      [&](const std::string& why) {  // dds/plan_wait.hpp: what a client following the plan reads
        p.error = cut(std::string(dds::kWaitingForWorker) + why);
        status_.running(id, p, started);
      });
  // However the plan ends (an exception included): no CEN solve is running any more, and the
  // references sent for it served their purpose.
  struct Cleanup {
    std::atomic<bool>& solving;
    RemoteWholeBody& wholebody;
    ~Cleanup() {
      solving = false;
      try {
        wholebody.dispose_references();
      } catch (const std::exception& e) {
        spdlog::debug("mato-cen: disposing of a plan's references: {}", e.what());
      }
    }
  } cleanup{solving_, wholebody};
  const auto end = [&](mato_msg_PlanState state, std::string reason) {
    if (job.lost->load()) return;  // silenced: another planner owns the plan now
    p.state = state;
    p.phase = mato_msg_PLAN_PHASE_NONE;
    p.error = cut(reason);
    if (state == mato_msg_PLAN_CONVERGED || state == mato_msg_PLAN_NOT_CONVERGED) p.progress = 1.0;
    status_.finished(id, p);
    const double total = to_seconds(monotonic_ns() - started);
    if (state == mato_msg_PLAN_FAILED)
      spdlog::warn("mato-cen: plan {} failed after {:.1f} s: {}", id, total, reason);
    else
      spdlog::info("mato-cen: plan {} {} after {:.1f} s{}{}", id, state_name(state), total,
                   reason.empty() ? "" : ": ", reason);
  };

  spdlog::info(
      "mato-cen: plan {} ('{}', robot '{}', planner {}, {} weights, {} iterations, attempt {}) "
      "started",
      id, spec.name, spec.robot, consensus::to_string(options.planner),
      consensus::to_string(options.weights), settings.policy.max_iterations, job.attempt);
  status_.running(id, p, started);
  const model::Robot* robot = nullptr;
  std::optional<centroidal::CentroidalProblem> problem;
  try {
    consensus::check_policy(settings.policy);
    robot = &robots_.get(spec.robot);
    problem = centroidal::make_problem(spec, *robot);
  } catch (const std::exception& e) {
    return end(mato_msg_PLAN_FAILED, fmt::format("cannot set the plan up: {}", e.what()));
  }

  const auto progress = [&](const consensus::Progress& step) {
    const consensus::IterationRecord& record = step.record;
    const auto iteration = static_cast<std::uint32_t>(record.iteration);
    switch (step.stage) {
      case consensus::Progress::Stage::Starting:
        p.iteration = iteration;
        p.phase = mato_msg_PLAN_PHASE_CENTROIDAL;
        solving_ = true;
        break;
      case consensus::Progress::Stage::Centroidal:
        solving_ = false;
        p.iterations.push_back(record);
        p.progress = (2.0 * iteration - 1.0) / solves;
        break;
      case consensus::Progress::Stage::WholeBody:
        p.iterations.back() = record;
        p.residuals = record.residuals;
        p.progress = 2.0 * iteration / solves;
        spdlog::info(
            "mato-cen: plan {} iteration {}: residuals CoM {:.3g} EE {:.3g} AM {:.3g} inertia {:.3g}",
            id, iteration, record.residuals.com, record.residuals.ee, record.residuals.am,
            record.residuals.inertia);
        break;
    }
    status_.running(id, p, started);
  };
  const consensus::PlanResult result =
      wbd_only
          ? consensus::wbd_only(*problem, *robot, settings.centroidal, wholebody, progress,
                                job.cancel.get())
          : consensus::alternate(*problem, *robot, settings, wholebody, progress, job.cancel.get());
  // The terminal status lists the iterations as the plan ended them: one that stopped during
  // its WBD solve keeps that solve's time, with wbd_ran false.
  p.iterations = result.iterations;
  p.residuals = result.final_residuals();
  switch (result.status) {
    case consensus::PlanStatus::Cancelled: return end(mato_msg_PLAN_CANCELLED, *job.cancel_reason);
    case consensus::PlanStatus::Failed: return end(mato_msg_PLAN_FAILED, result.reason);
    case consensus::PlanStatus::Done: break;
  }
  if (job.lost->load()) return;
  dds::Sample<mato_msg_Trajectory> msg =
      dds::to_msg(result.trajectory, id, robot->config.joint_order());
  trajectory_writer_.publish(msg);
  const bool converged = settings.policy.tolerances &&
                         consensus::within(result.final_residuals(), *settings.policy.tolerances);
  end(converged ? mato_msg_PLAN_CONVERGED : mato_msg_PLAN_NOT_CONVERGED, "");
}

void CenService::retire(std::uint64_t plan_id) {
  try {
    fleet_.finished(plan_id);
  } catch (const std::exception& e) {
    spdlog::error("mato-cen: plan {}: could not mark it done: {}", plan_id, e.what());
  }
  std::lock_guard lock(finished_mutex_);
  finished_.push_back(plan_id);
  while (finished_.size() > static_cast<std::size_t>(config_.keep_plans)) {
    const std::uint64_t old = finished_.front();
    finished_.pop_front();
    try {
      status_.dispose(old);
      dds::Sample<mato_msg_Trajectory> key;
      key->plan_id = old;
      trajectory_writer_.dispose(key.get());  // also for plans that published none
      trajectory_writer_.unregister(key.get());
      fleet_.retire(old);
    } catch (const std::exception& e) {
      spdlog::debug("mato-cen: retiring plan {}: {}", old, e.what());
    }
  }
}

}  // namespace mato::cen_service
