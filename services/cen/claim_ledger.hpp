#pragma once
// What mato-cen knows of every planner's claims on plans (PlanClaim samples and its own), and
// the one rule all planners apply to them, so that each plan has exactly one owner without a
// coordinator (docs/planning.md, "Planner fleet"):
//  * the claims of one attempt compete; an OWNED claim beats every bid (it was decided);
//  * among bids: a planner able to plan the request beats one that is not, then the lower
//    load wins, then the higher rendezvous score of (plan, planner), then the smaller name;
//  * withdrawn claims and planners found dead take no part.
// Pure bookkeeping: no DDS, no clock, no locks (its owner serialises the calls).
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "mato/dds/messages.hpp"

namespace mato::cen_service {

struct Claim {
  std::uint32_t attempt = 0;
  mato_msg_ClaimState state = mato_msg_CLAIM_BID;
  bool able = true;
  std::uint32_t load = 0;
};

// Whether claim `a` of planner `a_name` ranks before claim `b` of `b_name` for plan `plan_id`
// (bids of one attempt; the order is total and the same in every process).
bool ranks_before(std::uint64_t plan_id, const std::string& a_name, const Claim& a,
                  const std::string& b_name, const Claim& b);

class ClaimLedger {
 public:
  using Alive = std::function<bool(const std::string& planner)>;

  // Replaces the planner's claim on the plan.
  void record(std::uint64_t plan_id, const std::string& planner, const Claim& claim);
  void forget(std::uint64_t plan_id);

  // The planner whose claim wins attempt `attempt`, among the alive ones; nullopt: none.
  std::optional<std::string> winner(std::uint64_t plan_id, std::uint32_t attempt,
                                    const Alive& alive) const;
  // The highest attempt any planner claimed the plan in; nullopt: nobody claimed it yet.
  std::optional<std::uint32_t> latest_attempt(std::uint64_t plan_id) const;
  // Whether a planner reported the plan finished (CLAIM_DONE).
  bool done(std::uint64_t plan_id) const;
  // Whether an alive planner bids for or owns the plan in its latest attempt; false means the
  // plan is orphaned (every claimant of that attempt died or withdrew).
  bool held(std::uint64_t plan_id, const Alive& alive) const;
  // The planner that owned (CLAIM_OWNED or CLAIM_DONE) attempt `attempt`, alive or not.
  std::optional<std::string> owner(std::uint64_t plan_id, std::uint32_t attempt) const;

 private:
  std::map<std::uint64_t, std::map<std::string, Claim>> claims_;
};

}  // namespace mato::cen_service
