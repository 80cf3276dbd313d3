#include "planner_roster.hpp"

#include "mato/dds/sample.hpp"

namespace mato::cen_service {

PlannerRoster::PlannerRoster(std::string self, std::string self_participant, Nanoseconds timeout)
    : timeout_(timeout), names_({"PlannerStatus", "planner"}, kMaxPlanners) {
  names_.reserve(std::move(self), std::move(self_participant),
                 "give every mato-cen its own --planner");
}

std::optional<std::string> PlannerRoster::heard(const mato_msg_PlannerStatus& status,
                                                const std::string& participant, Nanoseconds now) {
  // The configured timeout, not the sender's heartbeat period: every mato-cen of a fleet shares it.
  return names_.heard(std::string(dds::text_of(status.planner)), participant,
                      {timeout_, status.state == mato_msg_PLANNER_STOPPING}, now);
}

PlannerRoster::Source PlannerRoster::claim_source(const std::string& planner,
                                                  const std::string& participant) const {
  const std::optional<std::string> bound = names_.participant_of(planner);
  if (!bound) return Source::Unbound;
  return *bound == participant ? Source::Verified : Source::Forged;
}

int PlannerRoster::others_alive(Nanoseconds now) const {
  int n = 0;
  for (const auto& [name, p] : names_.entries()) n += p.alive(now) ? 1 : 0;
  return n;
}

}  // namespace mato::cen_service
