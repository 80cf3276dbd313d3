#include "planner_gate.hpp"

#include <spdlog/fmt/fmt.h>

#include "mato/dds/sample.hpp"
#include "sender_cache.hpp"

namespace mato::wbd_service {

namespace {
constexpr double kLeasePeriods =
    6.0;  // heartbeat periods of silence before a planner is dead (mato-cen's rule)
}  // namespace

std::optional<std::string> PlannerGate::heard(const mato_msg_PlannerStatus& status,
                                              const std::string& participant, Nanoseconds now) {
  return planners_.heard(std::string(dds::text_of(status.planner)), participant,
                         {to_nanoseconds(kLeasePeriods * status.heartbeat_period_s),
                          status.state == mato_msg_PLANNER_STOPPING},
                         now);
}

PlannerGate::Verdict PlannerGate::judge(const Reference& reference, Nanoseconds now) const {
  if (reference.planner.empty() || reference.participant.empty()) return Verdict::Refuse;
  const std::optional<std::string> bound = planners_.participant_of(reference.planner);
  if (!bound) return Verdict::Wait;
  if (*bound == reference.participant) return Verdict::Serve;
  // Another participant heartbeats the name: a forgery while it lives, maybe a restarted
  // planner (whose heartbeat is on its way) once it is dead.
  return planners_.alive(reference.planner, now) ? Verdict::Refuse : Verdict::Wait;
}

std::string PlannerGate::describe(const Reference& reference) {
  const mato_msg_CentroidalReference& msg = reference.sample.data.get();
  return fmt::format(
      "a CentroidalReference for plan {} iteration {} naming mato-cen '{}' from participant {}",
      msg.plan_id, msg.iteration, reference.planner, planning::short_guid(reference.participant));
}

PlannerGate::Outcome PlannerGate::offer(Reference reference, Nanoseconds now) {
  Outcome out;
  switch (judge(reference, now)) {
    case Verdict::Serve: out.serve.push_back(std::move(reference)); break;
    case Verdict::Refuse:
      out.refused.push_back(
          reference.planner.empty()
              ? fmt::format("{}: it names no planner: refused, not answered", describe(reference))
              : fmt::format("{}, which does not heartbeat that planner: refused, not answered",
                            describe(reference)));
      break;
    case Verdict::Wait:
      if (parked_.size() >= max_parked_) {
        out.refused.push_back(
            fmt::format("{}, which has sent no heartbeat: refused, not answered ({} such "
                        "references wait already)",
                        describe(reference), parked_.size()));
        break;
      }
      parked_.push_back({std::move(reference), now});
      break;
  }
  return out;
}

PlannerGate::Outcome PlannerGate::release(Nanoseconds now) {
  Outcome out;
  for (auto it = parked_.begin(); it != parked_.end();) {
    const Verdict verdict = judge(it->reference, now);
    if (verdict == Verdict::Wait && now - it->since < park_time_) {
      ++it;
      continue;
    }
    if (verdict == Verdict::Serve) out.serve.push_back(std::move(it->reference));
    else if (verdict == Verdict::Refuse)
      out.refused.push_back(
          fmt::format("{}, which does not heartbeat that planner: refused, not answered",
                      describe(it->reference)));
    else
      out.refused.push_back(
          fmt::format("{}: no heartbeat of that planner from it within {:.1f} s: refused, not "
                      "answered",
                      describe(it->reference), to_seconds(park_time_)));
    it = parked_.erase(it);
  }
  return out;
}

}  // namespace mato::wbd_service
