// PlannerStatus, PlanClaim: the planner fleet's heartbeat and claims.
#include "validator.hpp"

namespace mato::dds {

using detail::Validator;

std::optional<std::string> validate(const mato_msg_PlannerStatus& msg) {
  Validator v("PlannerStatus");
  detail::check_header(v, msg.header);
  v.non_empty("planner", msg.planner);
  v.enumerator("state", msg.state, mato_msg_PLANNER_STOPPING);
  v.positive("heartbeat_period_s", msg.heartbeat_period_s);
  if (v.ok() && msg.heartbeat_period_s > kMaxHeartbeatPeriod)
    v.fail("heartbeat_period_s", "= {} is above {} s", msg.heartbeat_period_s, kMaxHeartbeatPeriod);
  if (v.ok() && msg.running > 1)
    v.fail("running", "= {}; a planner runs one plan at a time", msg.running);
  if (v.ok() && msg.queued >= kMaxPlannerLoad)
    v.fail("queued", "= {} is above the {} plans a planner may hold", msg.queued,
           kMaxPlannerLoad - 1);
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_PlanClaim& msg) {
  Validator v("PlanClaim");
  detail::check_header(v, msg.header);
  v.non_empty("planner", msg.planner);
  v.enumerator("state", msg.state, mato_msg_CLAIM_WITHDRAWN);
  if (v.ok() && msg.attempt > kMaxPlanAttempt)
    v.fail("attempt", "= {} is above {}: no plan moves that often", msg.attempt, kMaxPlanAttempt);
  if (v.ok() && msg.load > kMaxPlannerLoad)
    v.fail("load", "= {} is above the {} plans a planner may own", msg.load, kMaxPlannerLoad);
  return std::move(v).result();
}

}  // namespace mato::dds
