#pragma once
// Which participant may hand this worker work. A CentroidalReference names the mato-cen that
// sent it; it is served only when it comes from the DDS participant that heartbeats that planner
// (PlannerStatus; the participant's GUID is assigned by discovery, dds/origin.hpp), the
// counterpart of mato-cen taking a worker's answer only from the worker's own participant.
// Anyone else on an unsecured domain could otherwise keep the worker busy, or make it publish
// an answer under its name for a real plan's key.
//  * A planner's name belongs to the participant that heartbeats it (the planning services'
//    binding rule, name_binding.hpp), dead after 6 of its heartbeat periods of silence.
//  * A reference of a planner not heard yet (its heartbeat and its first reference may arrive
//    in either order) is parked until the heartbeat binds it, at most `park_time`, at most
//    `max_parked` at once; then it is served or refused.
// A refused reference is never answered: an answer would reach mato-cen as this worker's.
// Not thread-safe (the worker's DDS thread).
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "mato/core/clock.hpp"
#include "mato/dds/messages.hpp"
#include "mato/dds/reader.hpp"
#include "name_binding.hpp"

namespace mato::wbd_service {

class PlannerGate {
 public:
  static constexpr std::size_t kMaxPlanners = 256;  // names kept at most (name_binding.hpp)

  struct Reference {
    dds::Received<mato_msg_CentroidalReference> sample;
    std::string planner;      // as the reference names it
    std::string participant;  // its writer's ("" when the writer had left)
  };
  struct Outcome {
    std::vector<Reference> serve;      // from their planner's own participant
    std::vector<std::string> refused;  // one sentence each, for the log
  };

  PlannerGate(std::size_t max_parked, Nanoseconds park_time)
      : max_parked_(max_parked), park_time_(park_time),
        planners_({"PlannerStatus", "planner"}, kMaxPlanners) {}

  // A PlannerStatus from `participant`: nullopt when taken, else why it was refused.
  std::optional<std::string> heard(const mato_msg_PlannerStatus& status,
                                   const std::string& participant, Nanoseconds now);
  // A new reference addressed to this worker.
  Outcome offer(Reference reference, Nanoseconds now);
  // The parked references whose planner is now bound, or that waited too long.
  Outcome release(Nanoseconds now);
  std::size_t parked() const { return parked_.size(); }

 private:
  enum class Verdict { Serve, Wait, Refuse };
  Verdict judge(const Reference& reference, Nanoseconds now) const;
  static std::string describe(const Reference& reference);

  std::size_t max_parked_;
  Nanoseconds park_time_;
  planning::NameBinding<> planners_;
  struct Parked {
    Reference reference;
    Nanoseconds since = 0;
  };
  std::deque<Parked> parked_;
};

}  // namespace mato::wbd_service
