// `mato plan` over DDS: publish the PlanRequests (latched, so a mato-cen that starts later still
// gets them), follow their PlanStatus, take the Trajectory of each plan id once it is done.
// One plan shows its stage on the progress line; a batch (several motions) shows counts. SIGINT
// or the timeout cancel the unfinished plans (PlanCancel) before giving up.
#include <algorithm>
#include <map>

#include <spdlog/fmt/fmt.h>

#include "mato/core/clock.hpp"
#include "mato/dds/dds.hpp"
#include "mato/dds/plan_wait.hpp"
#include "plan_command.hpp"
#include "plan_iterations.hpp"

namespace mato::cli::plan {

namespace {

constexpr Nanoseconds kSecond = 1'000'000'000;

bool terminal(mato_msg_PlanState s) {
  return s == mato_msg_PLAN_CONVERGED || s == mato_msg_PLAN_NOT_CONVERGED ||
         s == mato_msg_PLAN_FAILED || s == mato_msg_PLAN_CANCELLED;
}

std::string stage_of(const mato_msg_PlanStatus& s) {
  switch (s.state) {
    case mato_msg_PLAN_QUEUED: return fmt::format("queued ({} ahead)", s.queue_position);
    case mato_msg_PLAN_RUNNING:
      if (s.phase == mato_msg_PLAN_PHASE_CENTROIDAL) return "CEN";
      if (s.phase == mato_msg_PLAN_PHASE_WHOLEBODY) {
        if (s.worker[0]) return fmt::format("WBD on {}", dds::text_of(s.worker));
        const std::string why(dds::text_of(s.error));  // dds/plan_wait.hpp: why no worker has it
        return why.starts_with(dds::kWaitingForWorker) ? "WBD: " + why
                                                       : "WBD: waiting for a worker";
      }
      return "running";
    case mato_msg_PLAN_CONVERGED: return "converged";
    case mato_msg_PLAN_NOT_CONVERGED: return "done";
    case mato_msg_PLAN_FAILED: return "failed";
    case mato_msg_PLAN_CANCELLED: return "cancelled";
  }
  return "?";
}

// One plan being followed.
struct Followed {
  std::uint64_t id = 0;
  std::optional<dds::Sample<mato_msg_PlanStatus>> status;
  std::optional<motion::Trajectory> trajectory;
  std::string note;               // the last PlanStatus.note shown
  double ended_s = 0.0;           // when its terminal status arrived (or the client gave up on it)
  double no_worker_since = -1.0;  // since when mato-cen says no worker is on its roster (-1: not)
  std::string given_up;           // why the client gave up on it (--worker-wait), "" while followed
  bool terminal() const { return status && plan::terminal(status->get().state); }
  bool ended() const { return terminal() || !given_up.empty(); }
};

// mato-cen's PlanStatus says the plan waits in its whole-body phase with no mato-wbd worker
// alive at all (dds/plan_wait.hpp): the reason after the prefix, else "".
std::string no_worker_reason(const mato_msg_PlanStatus& s) {
  if (s.state != mato_msg_PLAN_RUNNING || s.phase != mato_msg_PLAN_PHASE_WHOLEBODY || s.worker[0])
    return "";
  const std::string error(dds::text_of(s.error));
  if (!error.starts_with(dds::kWaitingForWorker) ||
      error.find(dds::kNoWorkerOnRoster) == std::string::npos)
    return "";
  return error.substr(dds::kWaitingForWorker.size());
}

// The outcome of a plan whose terminal status arrived.
Outcome outcome_of(const Followed& f) {
  Outcome o;
  const mato_msg_PlanStatus& s = f.status->get();
  for (const auto& it : dds::elements(s.iterations)) {
    const consensus::IterationRecord r =
        service::from_summary(it);  // no solver words in PlanStatus
    o.iterations.push_back({r.iteration, r.cen_s, r.wbd_s, r.residuals, {}, r.wbd_ran});
  }
  o.reason = std::string(dds::text_of(s.error));
  o.elapsed_s = f.ended_s;
  if (!f.given_up.empty() && !f.terminal()) {
    o.reason = f.given_up;
    return o;  // failed
  }
  o.planner_ended = true;
  if (s.state == mato_msg_PLAN_FAILED || s.state == mato_msg_PLAN_CANCELLED) {
    o.status = s.state == mato_msg_PLAN_FAILED ? "failed" : "cancelled";
    return o;
  }
  o.trajectory = f.trajectory;
  if (!o.trajectory) {
    o.status = "failed";
    o.reason = "mato-cen reported the plan done but its Trajectory did not arrive";
    return o;
  }
  o.status = "done";
  return o;
}

}  // namespace

std::vector<Outcome> plan_remote(std::vector<RemotePlan>& plans, const RemoteOptions& options) {
  const dds::DomainConfig domain = dds::DomainConfig::from_environment();
  dds::Participant participant(domain);
  dds::SignalStop stop(participant);
  dds::Reader<mato_msg_PlanStatus> status_reader(participant, dds::topics::plan_status);
  dds::Reader<mato_msg_Trajectory> trajectory_reader(participant, dds::topics::trajectory);
  dds::Writer<mato_msg_PlanRequest> request_writer(participant, dds::topics::plan_request);
  dds::Writer<mato_msg_PlanCancel> cancel_writer(participant, dds::topics::plan_cancel);
  std::vector<Followed> followed;
  std::map<std::uint64_t, std::size_t> index;
  for (RemotePlan& p : plans) {
    p.request->plan_id = p.plan_id;
    request_writer.publish(p.request);
    index[p.plan_id] = followed.size();
    Followed f;
    f.id = p.plan_id;
    followed.push_back(std::move(f));
  }
  const bool batch = followed.size() > 1;
  const Nanoseconds start = monotonic_ns();
  const Nanoseconds deadline = start + to_nanoseconds(options.timeout_s);
  const auto elapsed = [&] { return to_seconds(monotonic_ns() - start); };
  const auto take = [&] {
    for (auto& r : status_reader.take_valid(64))
      if (auto it = index.find(r.data->plan_id); r.meta.instance_alive && it != index.end()) {
        Followed& f = followed[it->second];
        if (f.ended()) continue;
        f.status = std::move(r.data);
        if (f.terminal()) f.ended_s = elapsed();
      }
    for (auto& r : trajectory_reader.take_valid(8))
      if (auto it = index.find(r.data->plan_id); r.meta.instance_alive && it != index.end())
        followed[it->second].trajectory = dds::from_msg(r.data.get());
  };

  ProgressLine line;
  std::string last_stage;
  bool cancel_sent = false;
  const auto cancel = [&](const std::string& reason) {
    if (cancel_sent) return;
    for (const Followed& f : followed) {
      if (f.ended()) continue;
      dds::Sample<mato_msg_PlanCancel> msg;
      msg->plan_id = f.id;
      dds::assign(msg->reason, reason.substr(0, sizeof msg->reason - 1));
      cancel_writer.publish(msg);
    }
    cancel_sent = true;
  };
  const auto cancel_one = [&](const Followed& f, const std::string& reason) {
    dds::Sample<mato_msg_PlanCancel> msg;
    msg->plan_id = f.id;
    dds::assign(msg->reason, reason.substr(0, sizeof msg->reason - 1));
    cancel_writer.publish(msg);
  };
  // --worker-wait: a plan whose mato-cen has no worker alive ends once that lasted so long.
  const auto give_up_without_workers = [&] {
    if (options.worker_wait_s <= 0) return;
    for (Followed& f : followed) {
      if (f.ended() || !f.status) continue;
      const std::string why = no_worker_reason(f.status->get());
      if (why.empty()) {
        f.no_worker_since = -1.0;
        continue;
      }
      if (f.no_worker_since < 0) f.no_worker_since = elapsed();
      if (elapsed() - f.no_worker_since < options.worker_wait_s) continue;
      cancel_one(f, "mato plan gave up: " + why);
      f.given_up = fmt::format(
          "mato-cen '{}': {} for {} s (--worker-wait); is mato-wbd running on DDS domain {}?",
          dds::text_of(f.status->get().planner), why, options.worker_wait_s, domain.domain_id);
      f.ended_s = elapsed();
    }
  };
  const auto show = [&] {
    if (options.quiet) return;
    for (Followed& f : followed) {  // a plan that moved to another mato-cen says so once
      if (!f.status) continue;
      const mato_msg_PlanStatus& s = f.status->get();
      if (const std::string note(dds::text_of(s.note)); !note.empty() && note != f.note) {
        line.finish();
        std::fprintf(stderr, "plan %llu: now on mato-cen '%s': %s\n",
                     static_cast<unsigned long long>(f.id),
                     std::string(dds::text_of(s.planner)).c_str(), note.c_str());
        f.note = note;
      }
    }
    std::string text, stage;
    if (batch) {
      int done = 0, failed = 0, running = 0, queued = 0, waiting = 0;
      for (const Followed& f : followed) {
        if (!f.status) ++waiting;
        else if (!f.given_up.empty()) ++failed;
        else if (f.terminal())
          ++(f.status->get().state == mato_msg_PLAN_FAILED ||
                     f.status->get().state == mato_msg_PLAN_CANCELLED
                 ? failed
                 : done);
        else if (f.status->get().state == mato_msg_PLAN_RUNNING) ++running;
        else ++queued;
      }
      stage = fmt::format(
          "{} plans: {} done, {} failed, {} running, {} queued, {} not yet seen by a mato-cen",
          followed.size(), done, failed, running, queued, waiting);
      text = fmt::format("{} | {:.0f} s", stage, elapsed());
    } else if (const Followed& f = followed.front(); f.status) {
      const mato_msg_PlanStatus& s = f.status->get();
      stage = stage_of(s);
      const motion::ConsensusResiduals r = dds::from_msg(s.residuals);
      bool have_residuals = false;  // once a whole-body solve has finished
      for (const auto& it : dds::elements(s.iterations))
        have_residuals = have_residuals || it.wbd_ran;
      text = progress_text(static_cast<int>(s.iteration), static_cast<int>(s.max_iterations), stage,
                           have_residuals ? &r : nullptr, elapsed());
      stage += std::to_string(s.iteration);
    } else {
      const bool any = request_writer.matched().current_count > 0;
      stage = any ? "sent, waiting for mato-cen" : "no mato-cen on this DDS domain yet";
      text = fmt::format("plan {}: {} ({:.0f} s)", f.id, stage, elapsed());
    }
    line.show(text, stage != last_stage);
    last_stage = stage;
  };

  Nanoseconds give_up = deadline;
  std::string give_up_reason;
  // A mato-cen shows by reading the requests (or, once gone, by the statuses it sent).
  const Nanoseconds planner_deadline =
      options.planner_wait_s > 0 ? start + to_nanoseconds(options.planner_wait_s) : deadline;
  bool planner_seen = false;
  while (true) {
    status_reader.wait_for_data(100'000'000);
    take();
    const Nanoseconds now = monotonic_ns();
    show();
    give_up_without_workers();
    if (std::all_of(followed.begin(), followed.end(), [](const Followed& f) { return f.ended(); }))
      break;
    planner_seen = planner_seen || request_writer.matched().current_count > 0 ||
                   std::any_of(followed.begin(), followed.end(),
                               [](const Followed& f) { return f.status.has_value(); });
    if (!planner_seen && now >= planner_deadline && !cancel_sent) {
      // The requests are latched: withdraw them, or a mato-cen started later plans for no one.
      cancel("mato plan gave up: no mato-cen on the domain");
      give_up_reason = fmt::format(
          "no mato-cen on DDS domain {}: nothing read mato/plan_request within {} s (--planner-wait); is one "
          "running with this MATO_DOMAIN_ID?",
          domain.domain_id, options.planner_wait_s);
      break;
    }
    if (stop.requested() && !cancel_sent) {
      cancel("cancelled from mato plan (interrupted)");
      give_up = now + 5 * kSecond;  // for mato-cen to confirm
      give_up_reason = "interrupted; mato-cen did not confirm the cancellation";
    }
    if (now >= deadline && !cancel_sent) {
      cancel(fmt::format("mato plan gave up after {} s", options.timeout_s));
      give_up = planner_seen ? now + 5 * kSecond : now;  // with no mato-cen, no one will confirm
      give_up_reason =
          fmt::format("no result within {} s (--timeout); cancellation sent", options.timeout_s);
    }
    if (now >= give_up) break;
  }
  line.finish();
  // Done plans: their trajectories are latched under the same plan ids.
  const auto missing = [&] {
    return std::any_of(followed.begin(), followed.end(), [](const Followed& f) {
      return f.terminal() && !f.trajectory &&
             (f.status->get().state == mato_msg_PLAN_NOT_CONVERGED ||
              f.status->get().state == mato_msg_PLAN_CONVERGED);
    });
  };
  const Nanoseconds until = std::max(deadline, monotonic_ns() + 10 * kSecond);
  while (missing() && monotonic_ns() < until && !stop.requested()) {
    trajectory_reader.wait_for_data(100'000'000);
    take();
  }
  std::vector<Outcome> outcomes;
  for (const Followed& f : followed) {
    if (f.ended()) {
      outcomes.push_back(outcome_of(f));
      continue;
    }
    Outcome o;
    o.status = stop.requested() ? "cancelled" : "failed";
    o.reason = give_up_reason;
    o.elapsed_s = elapsed();
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

Outcome plan_remote(dds::Sample<mato_msg_PlanRequest>& request, const RemoteOptions& options) {
  std::vector<RemotePlan> plans;
  plans.push_back({std::move(request), options.plan_id});
  return std::move(plan_remote(plans, options).front());
}

}  // namespace mato::cli::plan
