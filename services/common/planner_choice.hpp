#pragma once
// Which planner and which tracking weights a plan asks for, as PlanRequest carries them
// (planner_kind, weights: "" for the defaults): `mato plan` writes them, mato-cen checks them
// before it claims the plan, mato-wbd reads them from the reference's request.
#include <string>

#include "mato/consensus/options.hpp"
#include "mato/dds/messages.hpp"

namespace mato::service {

struct PlannerChoice {
  consensus::PlannerKind planner = consensus::PlannerKind::Consensus;
  consensus::WeightPolicy weights = consensus::WeightPolicy::Tuned;
  bool operator==(const PlannerChoice&) const = default;
};

// From the two texts ("" the defaults). Throws mato::Error naming the field, the value and the
// choices, e.g. "PlanRequest.planner_kind: unknown planner 'fast' (consensus: ...)".
PlannerChoice planner_choice(const std::string& planner_kind, const std::string& weights);
// The same from a request's fields (terminated or not: an unterminated one is named).
PlannerChoice planner_choice(const mato_msg_PlanRequest& msg);
// Writes the choice into the request ("" for a default, so requests that do not choose look as
// they did before the fields existed).
void set_planner_choice(mato_msg_PlanRequest& msg, const PlannerChoice& choice);

}  // namespace mato::service
