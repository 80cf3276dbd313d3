#pragma once
// PlanClaims naming a planner whose heartbeat has not arrived yet. Claims and heartbeats travel
// on two topics, so a planner's first claims can overtake its first PlannerStatus; they wait
// here until the heartbeat says which participant speaks for that planner (planner_roster.hpp),
// then count if they came from it. Bounded in number and age, so claims from names that never
// heartbeat cannot grow mato-cen. Pure bookkeeping: no DDS, no clock, no locks.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "claim_ledger.hpp"
#include "mato/core/clock.hpp"

namespace mato::cen_service {

class ParkedClaims {
 public:
  ParkedClaims(std::size_t capacity, Nanoseconds max_age)
      : capacity_(capacity), max_age_(max_age) {}

  // false (nothing kept) when full.
  bool park(std::uint64_t plan_id, const std::string& planner, const std::string& participant,
            const Claim& claim, Nanoseconds now);

  struct Released {
    std::vector<std::pair<std::uint64_t, Claim>> claims;  // in arrival order: record them so
    std::size_t refused = 0;                              // came from another participant
  };
  // `planner` heartbeats from `participant` now: its parked claims leave.
  Released release(const std::string& planner, const std::string& participant);

  struct Expired {
    std::string planner;
    std::string participant;
    std::size_t count = 0;
  };
  // Claims parked longer than max_age (their planner never heartbeat), one entry per sender.
  std::vector<Expired> expire(Nanoseconds now);

  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::uint64_t plan_id = 0;
    std::string planner;
    std::string participant;
    Claim claim;
    Nanoseconds at = 0;
  };
  std::size_t capacity_;
  Nanoseconds max_age_;
  std::deque<Entry> entries_;  // arrival order
};

}  // namespace mato::cen_service
