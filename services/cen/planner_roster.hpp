#pragma once
// The other mato-cen on the domain, from their PlannerStatus heartbeats (a verified PlanClaim
// also proves its planner alive). A planner is alive while it has been heard within the
// timeout and has not said it is stopping.
// Who speaks for a planner's name is the planning services' binding rule (name_binding.hpp):
// the participant that heartbeats it, and this planner's own name only this participant, so a
// sender on an unsecured domain cannot stop, revive or speak for a planner by writing its name.
// DDS thread only.
#include <cstddef>
#include <optional>
#include <string>

#include "mato/core/clock.hpp"
#include "mato/dds/messages.hpp"
#include "name_binding.hpp"
#include "sender_cache.hpp"

namespace mato::cen_service {

using planning::short_guid;

class PlannerRoster {
 public:
  static constexpr std::size_t kMaxPlanners = 256;  // names kept at most (name_binding.hpp)

  // `self_participant`: this planner's own participant GUID. A planner is dead after `timeout`
  // without a heartbeat or a verified claim.
  PlannerRoster(std::string self, std::string self_participant, Nanoseconds timeout);

  // A heartbeat from `participant` ("" when its writer has left): nullopt when taken, else why
  // it was refused (one sentence for the log). This planner's own heartbeats are ignored.
  std::optional<std::string> heard(const mato_msg_PlannerStatus& status,
                                   const std::string& participant, Nanoseconds now);

  enum class Source {
    Verified,  // the participant that heartbeats this planner
    Unbound,   // no heartbeat of this planner yet: its claims wait for one
    Forged     // another participant, or this planner's own name from elsewhere
  };
  Source claim_source(const std::string& planner, const std::string& participant) const;
  // The participant bound to `planner` (nullopt: none yet).
  std::optional<std::string> participant_of(const std::string& planner) const {
    return names_.participant_of(planner);
  }

  // A verified claim from `planner`: it is alive now (a stopping planner stays stopping).
  void heard_from(const std::string& planner, Nanoseconds now) { names_.refresh(planner, now); }
  // This planner is always alive to itself.
  bool alive(const std::string& planner, Nanoseconds now) const {
    return names_.alive(planner, now);
  }
  // nullopt while `planner` is alive; otherwise why not ("went silent: no heartbeat for 3.2 s,
  // timeout 3.0 s", "stopped").
  std::optional<std::string> dead(const std::string& planner, Nanoseconds now) const {
    return names_.dead(planner, now);
  }
  // Alive planners other than this one.
  int others_alive(Nanoseconds now) const;

 private:
  Nanoseconds timeout_;
  planning::NameBinding<> names_;
};

}  // namespace mato::cen_service
