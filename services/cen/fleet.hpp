#pragma once
// mato-cen's part in the planner fleet (docs/planning.md, "Planner fleet"): any number of
// mato-cen share one domain's requests, and each plan is owned by exactly one of them.
//  * Heartbeat: PlannerStatus every planner_timeout / 6; a planner silent for planner_timeout,
//    or STOPPING, is dead.
//  * Claim: for every request it holds, a planner publishes a PlanClaim bid (attempt 0, its
//    load, whether it can plan the request) and, claim_window later, compares the bids of that
//    attempt by the ledger's rule (claim_ledger.hpp). The winner marks its claim OWNED and alone
//    publishes the plan's PlanStatus and Trajectory; the others withdraw and keep watching.
//  * Failover: a plan not DONE whose claimants of the latest attempt are all dead is bid for
//    again with attempt + 1; the new owner starts it from iteration 1 with a note naming the
//    planner it moved from.
//  * An owner that sees an alive planner own a later attempt of its plan (it was taken for
//    dead), or lose the comparison of its own attempt, gives the plan up without a word.
// A new planner listens for max(2 claim_window, 2 heartbeat periods) before it bids, so that
// the claims already published reach it first.
//  * Senders: a heartbeat or claim counts only from the participant that heartbeats its planner
//    (planner_roster.hpp); claims of a planner not heard yet wait for its heartbeat
//    (parked_claims.hpp). Refused samples are logged, at most one line a second.
// DDS thread, except finished() (either thread).
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "cen_config.hpp"
#include "claim_ledger.hpp"
#include "mato/core/clock.hpp"
#include "mato/dds/dds.hpp"
#include "parked_claims.hpp"
#include "planner_roster.hpp"
#include "refusal_log.hpp"
#include "sender_cache.hpp"

namespace mato::cen_service {

class Fleet {
 public:
  struct Won {
    std::uint64_t plan_id = 0;
    std::uint32_t attempt = 0;
    std::string note;  // why it moved here ("" in attempt 0)
  };
  struct Decisions {
    std::vector<Won> won;                           // owned here now: queue, refuse or cancel them
    std::vector<std::uint64_t> lost;                // owned by another planner now: drop them
    std::vector<std::uint64_t> finished_elsewhere;  // held here, finished by their owner
  };

  // `config.planner` must be set (the name of this planner).
  Fleet(const CenConfig& config, dds::Participant& participant);

  const std::string& name() const { return name_; }
  dds::Reader<mato_msg_PlannerStatus>& planner_reader() { return planner_reader_; }
  dds::Reader<mato_msg_PlanClaim>& claim_reader() { return claim_reader_; }
  void take_planners(Nanoseconds now);
  void take_claims(Nanoseconds now);

  // `held`: the plans held here, each with whether it can be planned here; `owned`: the plans
  // this planner queued or runs.
  Decisions tick(Nanoseconds now, const std::vector<std::pair<std::uint64_t, bool>>& held,
                 const std::vector<std::uint64_t>& owned);
  // The heartbeat, when it is due (or at once with `stopping`).
  void heartbeat(Nanoseconds now, std::uint32_t queued, std::uint32_t running,
                 bool stopping = false);
  // The plan ended here (its terminal PlanStatus is out): CLAIM_DONE.
  void finished(std::uint64_t plan_id);
  // Disposes of this planner's claim on a plan retired long ago.
  void retire(std::uint64_t plan_id);
  int others_alive(Nanoseconds now) const;

 private:
  struct Pending {
    Claim claim;
    Nanoseconds decide_at = 0;
    std::string note;
  };
  void write(std::uint64_t plan_id, const Claim& claim);  // mutex_ held
  void bid(std::uint64_t plan_id, std::uint32_t attempt, bool able, std::uint32_t load,
           std::string note, Nanoseconds now);
  std::string move_note(std::uint64_t plan_id, std::uint32_t attempt, Nanoseconds now) const;

  std::string name_;
  Nanoseconds window_;
  Nanoseconds heartbeat_period_;
  Nanoseconds timeout_;  // planner_timeout
  Nanoseconds listen_until_;
  Nanoseconds next_heartbeat_ = 0;
  std::uint32_t finished_count_ = 0;
  std::string participant_;  // this planner's participant GUID

  dds::Reader<mato_msg_PlannerStatus> planner_reader_;
  dds::Reader<mato_msg_PlanClaim> claim_reader_;

  mutable std::mutex mutex_;  // everything below
  dds::Writer<mato_msg_PlannerStatus> planner_writer_;
  dds::Writer<mato_msg_PlanClaim> claim_writer_;
  PlannerRoster roster_;
  ParkedClaims parked_;
  ClaimLedger ledger_;
  planning::SenderCache senders_;
  planning::RefusalLog refusals_{"mato-cen"};
  std::map<std::uint64_t, Claim> mine_;       // this planner's latest claim on each plan
  std::map<std::uint64_t, Pending> pending_;  // bids not yet compared
};

}  // namespace mato::cen_service
