#include "parked_claims.hpp"

#include <algorithm>

namespace mato::cen_service {

bool ParkedClaims::park(std::uint64_t plan_id, const std::string& planner,
                        const std::string& participant, const Claim& claim, Nanoseconds now) {
  if (entries_.size() >= capacity_) return false;
  entries_.push_back({plan_id, planner, participant, claim, now});
  return true;
}

ParkedClaims::Released ParkedClaims::release(const std::string& planner,
                                             const std::string& participant) {
  Released out;
  std::erase_if(entries_, [&](const Entry& e) {
    if (e.planner != planner) return false;
    if (e.participant == participant) out.claims.emplace_back(e.plan_id, e.claim);
    else ++out.refused;
    return true;
  });
  return out;
}

std::vector<ParkedClaims::Expired> ParkedClaims::expire(Nanoseconds now) {
  std::vector<Expired> out;
  while (!entries_.empty() && now - entries_.front().at > max_age_) {
    const Entry& e = entries_.front();
    auto it = std::find_if(out.begin(), out.end(), [&](const Expired& x) {
      return x.planner == e.planner && x.participant == e.participant;
    });
    if (it == out.end()) out.push_back({e.planner, e.participant, 1});
    else ++it->count;
    entries_.pop_front();
  }
  return out;
}

}  // namespace mato::cen_service
