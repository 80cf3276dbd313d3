#pragma once
// The other mato-cen on the domain, from their PlannerStatus heartbeats (a verified PlanClaim
// also proves its planner alive). A planner is alive while it has been heard within the
// timeout and has not said it is stopping.
// A name is bound to the DDS participant that heartbeats it (its writer's GUID, assigned by
// discovery, dds/origin.hpp): while that participant is alive, a heartbeat or a claim naming
// the planner from any other participant is refused, so a sender on an unsecured domain cannot
// stop, revive or speak for a planner by writing its name. A name whose participant died may
// be taken by a new one (a planner restarted under its configured name). DDS thread only.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "mato/core/clock.hpp"
#include "mato/dds/messages.hpp"
#include "sender_cache.hpp"

namespace mato::cen_service {

using planning::short_guid;

class PlannerRoster {
 public:
  // Names kept at most; beyond it, planners silent for ten timeouts are forgotten first.
  static constexpr std::size_t kMaxPlanners = 256;

  // `self_participant`: this planner's own participant GUID.
  PlannerRoster(std::string self, std::string self_participant, Nanoseconds timeout)
      : self_(std::move(self)), self_participant_(std::move(self_participant)), timeout_(timeout) {}

  // A heartbeat from `participant` ("" when its writer has left): nullopt when taken, else why
  // it was refused (one sentence for the log). This planner's own heartbeats are ignored.
  std::optional<std::string> heard(const mato_msg_PlannerStatus& status, const std::string& participant,
                                   Nanoseconds now);

  enum class Source {
    Verified,  // the participant that heartbeats this planner
    Unbound,   // no heartbeat of this planner yet: its claims wait for one
    Forged     // another participant, or this planner's own name from elsewhere
  };
  Source claim_source(const std::string& planner, const std::string& participant) const;
  // The participant bound to `planner` (nullopt: none yet).
  std::optional<std::string> participant_of(const std::string& planner) const;

  // A verified claim from `planner`: it is alive now (a stopping planner stays stopping).
  void heard_from(const std::string& planner, Nanoseconds now);
  // This planner is always alive to itself.
  bool alive(const std::string& planner, Nanoseconds now) const;
  // nullopt while `planner` is alive; otherwise why not ("went silent: no heartbeat for 3.2 s,
  // timeout 3.0 s", "stopped").
  std::optional<std::string> dead(const std::string& planner, Nanoseconds now) const;
  // Alive planners other than this one.
  int others_alive(Nanoseconds now) const;

 private:
  struct Planner {
    mato_msg_PlannerState state = mato_msg_PLANNER_SERVING;
    Nanoseconds last_heard = 0;
    std::string participant;
  };
  bool alive(const Planner& p, Nanoseconds now) const {
    return p.state != mato_msg_PLANNER_STOPPING && now - p.last_heard <= timeout_;
  }
  bool make_room(Nanoseconds now);

  std::string self_;
  std::string self_participant_;
  Nanoseconds timeout_;
  std::map<std::string, Planner> planners_;
};

}  // namespace mato::cen_service
