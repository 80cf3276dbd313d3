#include "planner_roster.hpp"

#include <spdlog/fmt/fmt.h>

#include "mato/dds/sample.hpp"

namespace mato::cen_service {

std::optional<std::string> PlannerRoster::heard(const mato_msg_PlannerStatus& status, const std::string& participant,
                                                Nanoseconds now) {
  const std::string name(dds::text_of(status.planner));
  if (name == self_) {
    if (participant == self_participant_) return std::nullopt;
    return fmt::format("a PlannerStatus from participant {} names this planner, '{}': refused (give every mato-cen "
                       "its own --planner)",
                       short_guid(participant), name);
  }
  if (participant.empty())
    return fmt::format("a PlannerStatus naming '{}' from a writer that has left: refused (its sender is unknown)", name);
  auto it = planners_.find(name);
  if (it == planners_.end()) {
    if (!make_room(now))
      return fmt::format("a PlannerStatus naming '{}': refused, {} planners are known already", name, kMaxPlanners);
    it = planners_.emplace(name, Planner{}).first;
  } else if (it->second.participant != participant) {
    if (!it->second.participant.empty() && alive(it->second, now))
      return fmt::format("a PlannerStatus naming '{}' from participant {}: refused, participant {} heartbeats that "
                         "planner",
                         name, short_guid(participant), short_guid(it->second.participant));
  }
  Planner& p = it->second;
  p.participant = participant;
  p.state = status.state;
  p.last_heard = now;
  return std::nullopt;
}

bool PlannerRoster::make_room(Nanoseconds now) {
  if (planners_.size() < kMaxPlanners) return true;
  for (auto it = planners_.begin(); it != planners_.end();)
    it = now - it->second.last_heard > 10 * timeout_ ? planners_.erase(it) : std::next(it);
  return planners_.size() < kMaxPlanners;
}

PlannerRoster::Source PlannerRoster::claim_source(const std::string& planner, const std::string& participant) const {
  if (planner == self_) return participant == self_participant_ ? Source::Verified : Source::Forged;
  const std::optional<std::string> bound = participant_of(planner);
  if (!bound) return Source::Unbound;
  return *bound == participant ? Source::Verified : Source::Forged;
}

std::optional<std::string> PlannerRoster::participant_of(const std::string& planner) const {
  if (planner == self_) return self_participant_;
  auto it = planners_.find(planner);
  if (it == planners_.end() || it->second.participant.empty()) return std::nullopt;
  return it->second.participant;
}

void PlannerRoster::heard_from(const std::string& planner, Nanoseconds now) {
  auto it = planners_.find(planner);
  if (it != planners_.end()) it->second.last_heard = now;
}

bool PlannerRoster::alive(const std::string& planner, Nanoseconds now) const {
  if (planner == self_) return true;
  auto it = planners_.find(planner);
  return it != planners_.end() && alive(it->second, now);
}

std::optional<std::string> PlannerRoster::dead(const std::string& planner, Nanoseconds now) const {
  if (planner == self_) return std::nullopt;
  auto it = planners_.find(planner);
  if (it == planners_.end()) return "was never heard";
  if (it->second.state == mato_msg_PLANNER_STOPPING) return "stopped";
  if (now - it->second.last_heard > timeout_)
    return fmt::format("went silent: no heartbeat for {:.1f} s, timeout {:.1f} s",
                       to_seconds(now - it->second.last_heard), to_seconds(timeout_));
  return std::nullopt;
}

int PlannerRoster::others_alive(Nanoseconds now) const {
  int n = 0;
  for (const auto& [name, p] : planners_) n += name != self_ && alive(p, now) ? 1 : 0;
  return n;
}

}  // namespace mato::cen_service
