#include "fleet.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "mato/core/error.hpp"
#include "mato/dds/origin.hpp"
#include "mato/dds/validate.hpp"

namespace mato::cen_service {

namespace {

constexpr std::size_t kParkedClaims = 1024;  // claims of not-yet-heard planners kept at most

}  // namespace

Fleet::Fleet(const CenConfig& config, dds::Participant& participant)
    : name_(config.planner), window_(to_nanoseconds(config.claim_window)),
      heartbeat_period_(to_nanoseconds(config.planner_timeout / 6.0)),
      timeout_(to_nanoseconds(config.planner_timeout)),
      listen_until_(monotonic_ns() + std::max(2 * window_, 2 * heartbeat_period_)),
      participant_(dds::participant_guid(participant)),
      planner_reader_(participant, dds::topics::planner_status),
      claim_reader_(participant, dds::topics::plan_claim),
      planner_writer_(participant, dds::topics::planner_status),
      claim_writer_(participant, dds::topics::plan_claim),
      roster_(config.planner, participant_, timeout_), parked_(kParkedClaims, timeout_) {
  // A default <host>/<pid> name can be longer than the wire's Name; say so now rather than fail
  // every claim later.
  ensure(
      !name_.empty() && name_.size() < sizeof(mato_msg_PlanClaim{}.planner),
      "mato-cen: the planner name '{}' does not fit PlanClaim.planner (1 to 63 bytes); give --planner",
      name_);
}

void Fleet::take_planners(Nanoseconds now) {
  std::lock_guard lock(mutex_);
  for (auto& r : planner_reader_.take_valid(32)) {
    if (!r.meta.instance_alive) continue;  // a planner gone is noticed by its silence
    const std::string from = senders_.participant(planner_reader_, r.meta.publication);
    if (auto why = roster_.heard(r.data.get(), from, now)) {
      refusals_.refused(*why, now);
      continue;
    }
    const std::string planner(dds::text_of(r.data->planner));
    if (planner == name_ || parked_.size() == 0) continue;
    const ParkedClaims::Released released = parked_.release(planner, from);
    for (const auto& [id, claim] : released.claims) ledger_.record(id, planner, claim);
    if (released.refused > 0)
      refusals_.refused(
          fmt::format("{} PlanClaims naming mato-cen '{}' came from another participant than its "
                      "heartbeat: refused",
                      released.refused, planner),
          now);
  }
}

void Fleet::take_claims(Nanoseconds now) {
  std::lock_guard lock(mutex_);
  for (auto& r : claim_reader_.take_valid(64)) {
    // Disposed claims (plans retired by their owner) and those of dead writers are kept: what a
    // dead planner owned is exactly what must move.
    if (!r.meta.instance_alive) continue;
    const mato_msg_PlanClaim& msg = r.data.get();
    const std::string planner(dds::text_of(msg.planner));
    const std::string from = senders_.participant(claim_reader_, r.meta.publication);
    const Claim claim{msg.attempt, msg.state, msg.able, msg.load};
    switch (roster_.claim_source(planner, from)) {
      case PlannerRoster::Source::Verified:
        if (planner == name_) break;  // this planner's own claims are recorded when written
        roster_.heard_from(planner, now);
        ledger_.record(msg.plan_id, planner, claim);
        break;
      case PlannerRoster::Source::Unbound:
        if (!parked_.park(msg.plan_id, planner, from, claim, now))
          refusals_.refused(
              fmt::format(
                  "a PlanClaim on plan {} naming mato-cen '{}', which has sent no heartbeat: "
                  "refused, {} such claims wait already",
                  msg.plan_id, planner, kParkedClaims),
              now);
        break;
      case PlannerRoster::Source::Forged:
        refusals_.refused(
            fmt::format(
                "a PlanClaim on plan {} naming mato-cen '{}' from participant {}, which does "
                "not heartbeat that planner: refused",
                msg.plan_id, planner, short_guid(from)),
            now);
        break;
    }
  }
}

void Fleet::write(std::uint64_t plan_id, const Claim& claim) {
  ledger_.record(plan_id, name_, claim);
  mine_[plan_id] = claim;
  dds::Sample<mato_msg_PlanClaim> msg;
  msg->plan_id = plan_id;
  dds::assign(msg->planner, name_, "PlanClaim.planner");
  msg->attempt = claim.attempt;
  msg->state = claim.state;
  msg->able = claim.able;
  msg->load = claim.load;
  claim_writer_.publish(msg);
}

void Fleet::bid(std::uint64_t plan_id, std::uint32_t attempt, bool able, std::uint32_t load,
                std::string note, Nanoseconds now) {
  const Claim claim{attempt, mato_msg_CLAIM_BID, able, load};
  write(plan_id, claim);
  pending_[plan_id] = {claim, now + window_, std::move(note)};
  spdlog::debug("mato-cen: plan {}: bid for attempt {} (load {}{})", plan_id, attempt, load,
                able ? "" : ", unable");
}

std::string Fleet::move_note(std::uint64_t plan_id, std::uint32_t attempt, Nanoseconds now) const {
  if (attempt == 0) return "";
  const std::optional<std::string> previous = ledger_.owner(plan_id, attempt - 1);
  if (!previous)
    return "moved: its planner stopped answering before it started; restarted from iteration 1";
  const std::string why = roster_.dead(*previous, now).value_or("gave it up");
  return fmt::format("moved from mato-cen '{}' ({}); restarted from iteration 1", *previous, why);
}

Fleet::Decisions Fleet::tick(Nanoseconds now,
                             const std::vector<std::pair<std::uint64_t, bool>>& held,
                             const std::vector<std::uint64_t>& owned) {
  std::lock_guard lock(mutex_);
  Decisions d;
  for (const ParkedClaims::Expired& e : parked_.expire(now))
    refusals_.refused(
        fmt::format("{} PlanClaims naming mato-cen '{}' (participant {}), which sent no heartbeat "
                    "within {:.1f} s: dropped",
                    e.count, e.planner, short_guid(e.participant), to_seconds(timeout_)),
        now);
  if (now < listen_until_) return d;
  const auto alive = [&](const std::string& planner) { return roster_.alive(planner, now); };
  auto load = static_cast<std::uint32_t>(owned.size());

  // Bids whose window has passed: compare.
  for (auto it = pending_.begin(); it != pending_.end();) {
    const auto& [id, p] = *it;
    if (now < p.decide_at) {
      ++it;
      continue;
    }
    const std::optional<std::string> winner = ledger_.winner(id, p.claim.attempt, alive);
    Claim claim = p.claim;
    if (winner == name_) {
      claim.state = mato_msg_CLAIM_OWNED;
      write(id, claim);
      d.won.push_back({id, claim.attempt, p.note});
      ++load;
      spdlog::info("mato-cen: plan {}: claimed (attempt {})", id, claim.attempt);
    } else {
      claim.state = mato_msg_CLAIM_WITHDRAWN;
      write(id, claim);
      spdlog::info("mato-cen: plan {}: '{}' plans it (attempt {})", id, winner.value_or("?"),
                   claim.attempt);
    }
    it = pending_.erase(it);
  }

  // Held plans: finished elsewhere, not claimed yet, open for bids, or orphaned.
  for (const auto& [id, able] : held) {
    if (pending_.contains(id)) continue;
    if (ledger_.done(id)) {
      d.finished_elsewhere.push_back(id);
      ledger_.forget(id);
      mine_.erase(id);
      continue;
    }
    const std::optional<std::uint32_t> latest = ledger_.latest_attempt(id);
    if (!latest) {
      bid(id, 0, able, load, "", now);
      continue;
    }
    const auto mine = mine_.find(id);
    const bool took_part = mine != mine_.end() && mine->second.attempt == *latest;
    if (ledger_.held(id, alive)) {
      // Bidding still open (nobody owns this attempt yet): join it; the rule settles it.
      if (!took_part && !ledger_.owner(id, *latest))
        bid(id, *latest, able, load, move_note(id, *latest, now), now);
      continue;
    }
    // Every claimant of the latest attempt is dead or withdrew: the plan moves.
    if (*latest >= dds::kMaxPlanAttempt) {  // the others would refuse the claim
      refusals_.refused(fmt::format("plan {} has moved {} times: not moved again", id, *latest),
                        now);
      continue;
    }
    const std::uint32_t attempt = *latest + 1;
    std::string note = move_note(id, attempt, now);
    spdlog::warn("mato-cen: plan {}: {}", id, note);
    bid(id, attempt, able, load, std::move(note), now);
  }

  // Plans this planner owns that another alive planner owns in a later attempt, or wins.
  for (std::uint64_t id : owned) {
    const auto mine = mine_.find(id);
    if (mine == mine_.end() || mine->second.state != mato_msg_CLAIM_OWNED) continue;
    const std::uint32_t attempt = mine->second.attempt;
    const std::optional<std::uint32_t> latest = ledger_.latest_attempt(id);
    const bool superseded = latest && *latest > attempt && ledger_.held(id, alive);
    const std::optional<std::string> winner = ledger_.winner(id, attempt, alive);
    if (!superseded && winner == name_) continue;
    Claim claim = mine->second;
    claim.state = mato_msg_CLAIM_WITHDRAWN;
    write(id, claim);
    d.lost.push_back(id);
    spdlog::warn("mato-cen: plan {}: another mato-cen owns it now ({}); giving it up", id,
                 superseded ? "a later attempt" : winner.value_or("?"));
  }
  return d;
}

void Fleet::heartbeat(Nanoseconds now, std::uint32_t queued, std::uint32_t running, bool stopping) {
  std::lock_guard lock(mutex_);
  if (!stopping && now < next_heartbeat_) return;
  next_heartbeat_ = now + heartbeat_period_;
  dds::Sample<mato_msg_PlannerStatus> msg;
  dds::assign(msg->planner, name_, "PlannerStatus.planner");
  msg->state = stopping ? mato_msg_PLANNER_STOPPING : mato_msg_PLANNER_SERVING;
  msg->heartbeat_period_s = to_seconds(heartbeat_period_);
  msg->queued = queued;
  msg->running = std::min<std::uint32_t>(running, 1);
  msg->finished = finished_count_;
  planner_writer_.publish(msg);
}

void Fleet::finished(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  Claim claim = mine_.contains(plan_id) ? mine_[plan_id] : Claim{};
  claim.state = mato_msg_CLAIM_DONE;
  write(plan_id, claim);
  ++finished_count_;
}

void Fleet::retire(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  mine_.erase(plan_id);
  ledger_.forget(plan_id);
  dds::Sample<mato_msg_PlanClaim> key;
  key->plan_id = plan_id;
  dds::assign(key->planner, name_, "PlanClaim.planner");
  claim_writer_.dispose(key.get());
  claim_writer_.unregister(key.get());
}

int Fleet::others_alive(Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  return roster_.others_alive(now);
}

}  // namespace mato::cen_service
