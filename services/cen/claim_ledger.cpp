#include "claim_ledger.hpp"

#include <algorithm>

#include "rendezvous.hpp"

namespace mato::cen_service {

bool ranks_before(std::uint64_t plan_id, const std::string& a_name, const Claim& a,
                  const std::string& b_name, const Claim& b) {
  const bool a_owned = a.state == mato_msg_CLAIM_OWNED || a.state == mato_msg_CLAIM_DONE;
  const bool b_owned = b.state == mato_msg_CLAIM_OWNED || b.state == mato_msg_CLAIM_DONE;
  if (a_owned != b_owned) return a_owned;
  if (a.able != b.able) return a.able;
  if (a.load != b.load) return a.load < b.load;
  const std::uint64_t sa = rendezvous_score(plan_id, a_name),
                      sb = rendezvous_score(plan_id, b_name);
  if (sa != sb) return sa > sb;
  return a_name < b_name;
}

void ClaimLedger::record(std::uint64_t plan_id, const std::string& planner, const Claim& claim) {
  claims_[plan_id][planner] = claim;
}

void ClaimLedger::forget(std::uint64_t plan_id) { claims_.erase(plan_id); }

std::optional<std::string> ClaimLedger::winner(std::uint64_t plan_id, std::uint32_t attempt,
                                               const Alive& alive) const {
  auto it = claims_.find(plan_id);
  if (it == claims_.end()) return std::nullopt;
  const std::string* best_name = nullptr;
  const Claim* best = nullptr;
  for (const auto& [name, claim] : it->second) {
    if (claim.attempt != attempt || claim.state == mato_msg_CLAIM_WITHDRAWN || !alive(name))
      continue;
    if (!best || ranks_before(plan_id, name, claim, *best_name, *best)) {
      best_name = &name;
      best = &claim;
    }
  }
  if (!best) return std::nullopt;
  return *best_name;
}

std::optional<std::uint32_t> ClaimLedger::latest_attempt(std::uint64_t plan_id) const {
  auto it = claims_.find(plan_id);
  if (it == claims_.end() || it->second.empty()) return std::nullopt;
  std::uint32_t latest = 0;
  for (const auto& [name, claim] : it->second) latest = std::max(latest, claim.attempt);
  return latest;
}

bool ClaimLedger::done(std::uint64_t plan_id) const {
  auto it = claims_.find(plan_id);
  if (it == claims_.end()) return false;
  for (const auto& [name, claim] : it->second)
    if (claim.state == mato_msg_CLAIM_DONE) return true;
  return false;
}

bool ClaimLedger::held(std::uint64_t plan_id, const Alive& alive) const {
  const std::optional<std::uint32_t> latest = latest_attempt(plan_id);
  if (!latest) return false;
  return winner(plan_id, *latest, alive).has_value();
}

std::optional<std::string> ClaimLedger::owner(std::uint64_t plan_id, std::uint32_t attempt) const {
  auto it = claims_.find(plan_id);
  if (it == claims_.end()) return std::nullopt;
  for (const auto& [name, claim] : it->second)
    if (claim.attempt == attempt &&
        (claim.state == mato_msg_CLAIM_OWNED || claim.state == mato_msg_CLAIM_DONE))
      return name;
  return std::nullopt;
}

}  // namespace mato::cen_service
