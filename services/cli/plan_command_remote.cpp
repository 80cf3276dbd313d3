// `mato plan` over DDS: publish the PlanRequest (latched, so a mato-cen that starts later still
// gets it), follow PlanStatus, take the Trajectory of the plan id once it is done. SIGINT or the
// timeout cancel the plan (PlanCancel) before giving up.
#include <spdlog/fmt/fmt.h>

#include "mato/core/clock.hpp"
#include "mato/dds/dds.hpp"
#include "plan_command.hpp"

namespace mato::cli::plan {

namespace {

constexpr Nanoseconds kSecond = 1'000'000'000;

bool terminal(mato_msg_PlanState s) {
  return s == mato_msg_PLAN_CONVERGED || s == mato_msg_PLAN_NOT_CONVERGED || s == mato_msg_PLAN_FAILED ||
         s == mato_msg_PLAN_CANCELLED;
}

std::string stage_of(const mato_msg_PlanStatus& s) {
  switch (s.state) {
    case mato_msg_PLAN_QUEUED: return fmt::format("queued ({} ahead)", s.queue_position);
    case mato_msg_PLAN_RUNNING:
      if (s.phase == mato_msg_PLAN_PHASE_CENTROIDAL) return "CEN";
      if (s.phase == mato_msg_PLAN_PHASE_WHOLEBODY)
        return s.worker[0] ? fmt::format("WBD on {}", dds::text_of(s.worker)) : "WBD: waiting for a worker";
      return "running";
    case mato_msg_PLAN_CONVERGED: return "converged";
    case mato_msg_PLAN_NOT_CONVERGED: return "done";
    case mato_msg_PLAN_FAILED: return "failed";
    case mato_msg_PLAN_CANCELLED: return "cancelled";
  }
  return "?";
}

}  // namespace

Outcome plan_remote(dds::Sample<mato_msg_PlanRequest>& request, const RemoteOptions& options) {
  dds::Participant participant(dds::DomainConfig::from_environment());
  dds::SignalStop stop(participant);
  dds::Reader<mato_msg_PlanStatus> status_reader(participant, dds::topics::plan_status);
  dds::Reader<mato_msg_Trajectory> trajectory_reader(participant, dds::topics::trajectory);
  dds::Writer<mato_msg_PlanRequest> request_writer(participant, dds::topics::plan_request);
  dds::Writer<mato_msg_PlanCancel> cancel_writer(participant, dds::topics::plan_cancel);
  const std::uint64_t id = options.plan_id;
  request->plan_id = id;
  request_writer.publish(request);
  const Nanoseconds start = monotonic_ns();
  const Nanoseconds deadline = start + to_nanoseconds(options.timeout_s);
  const auto elapsed = [&] { return to_seconds(monotonic_ns() - start); };

  Outcome o;
  ProgressLine line;
  std::string last_stage;
  std::optional<dds::Sample<mato_msg_PlanStatus>> status;
  bool cancel_sent = false;
  const auto cancel = [&](const std::string& reason) {
    if (cancel_sent) return;
    dds::Sample<mato_msg_PlanCancel> msg;
    msg->plan_id = id;
    dds::assign(msg->reason, reason.substr(0, sizeof msg->reason - 1));
    cancel_writer.publish(msg);
    cancel_sent = true;
  };
  Nanoseconds give_up = deadline;
  std::string give_up_reason;
  while (true) {
    status_reader.wait_for_data(100'000'000);
    for (auto& r : status_reader.take_valid(16))
      if (r.meta.instance_alive && r.data->plan_id == id) status = std::move(r.data);
    const Nanoseconds now = monotonic_ns();
    if (status && !options.quiet) {
      const mato_msg_PlanStatus& s = status->get();
      const std::string stage = stage_of(s);
      const motion::ConsensusResiduals r = dds::from_msg(s.residuals);
      bool have_residuals = false;  // once a whole-body solve has finished
      for (const auto& it : dds::elements(s.iterations)) have_residuals = have_residuals || it.wbd_solve_time_s > 0;
      line.show(progress_text(static_cast<int>(s.iteration), static_cast<int>(s.max_iterations), stage,
                              have_residuals ? &r : nullptr, elapsed()),
                stage + std::to_string(s.iteration) != last_stage);
      last_stage = stage + std::to_string(s.iteration);
    } else if (!status && !options.quiet) {
      const bool any = request_writer.matched().current_count > 0;
      const std::string stage = any ? "sent, waiting for mato-cen" : "no mato-cen on this DDS domain yet";
      line.show(fmt::format("plan {}: {} ({:.0f} s)", id, stage, elapsed()), stage != last_stage);
      last_stage = stage;
    }
    if (status && terminal(status->get().state)) break;
    if (stop.requested() && !cancel_sent) {
      cancel("cancelled from mato plan (interrupted)");
      give_up = now + 5 * kSecond;  // for mato-cen to confirm
      give_up_reason = "interrupted; mato-cen did not confirm the cancellation";
    }
    if (now >= deadline && !cancel_sent) {
      cancel(fmt::format("mato plan gave up after {} s", options.timeout_s));
      give_up = now + 5 * kSecond;
      give_up_reason = fmt::format("no result within {} s (--timeout); cancellation sent", options.timeout_s);
    }
    if (now >= give_up) {
      line.finish();
      o.status = stop.requested() ? "cancelled" : "failed";
      o.reason = give_up_reason;
      o.elapsed_s = elapsed();
      return o;
    }
  }
  line.finish();
  const mato_msg_PlanStatus& s = status->get();
  for (const auto& it : dds::elements(s.iterations))
    o.iterations.push_back({static_cast<int>(it.iteration), it.cen_solve_time_s, it.wbd_solve_time_s,
                            dds::from_msg(it.residuals), {}});  // PlanStatus carries no solver words
  o.reason = std::string(dds::text_of(s.error));
  if (s.state == mato_msg_PLAN_FAILED || s.state == mato_msg_PLAN_CANCELLED) {
    o.status = s.state == mato_msg_PLAN_FAILED ? "failed" : "cancelled";
    o.elapsed_s = elapsed();
    return o;
  }
  // Done: the trajectory is latched under the same plan id.
  const Nanoseconds until = std::max(deadline, monotonic_ns() + 10 * kSecond);
  while (!o.trajectory && monotonic_ns() < until && !stop.requested()) {
    trajectory_reader.wait_for_data(100'000'000);
    for (auto& r : trajectory_reader.take_valid(8))
      if (r.meta.instance_alive && r.data->plan_id == id) o.trajectory = dds::from_msg(r.data.get());
  }
  o.elapsed_s = elapsed();
  if (!o.trajectory) {
    o.status = "failed";
    o.reason = "mato-cen reported the plan done but its Trajectory did not arrive";
    return o;
  }
  o.status = "done";
  return o;
}

}  // namespace mato::cli::plan
