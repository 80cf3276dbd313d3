#pragma once
// Checks of received samples: what the type system of the wire cannot say (NaN and Inf,
// values out of range, unnormalised quaternions, knots not increasing in time, wrong counts,
// enum values out of range, unterminated strings). Each returns the first problem as one
// sentence naming the field, e.g. "RobotState.joints.position[7] is NaN", or nullopt when
// the sample is fine, so that a service can drop a bad sample and carry on.
#include <cstdint>
#include <optional>
#include <string>

#include "mato/core/error.hpp"
#include "mato/dds/messages.hpp"

namespace mato::dds {

// Quaternions on the wire must have |norm - 1| below this.
inline constexpr double kQuaternionTolerance = 1e-6;
// Planner fleet bounds (docs/planning.md, "Planner fleet"). A plan moves once per owner that
// died holding it, so a thousand moves is no fleet's; a planner owns at most mato-cen's largest
// max_queue plans plus the running one; its heartbeat comes every sixth of a planner_timeout of
// at most 600 s.
inline constexpr std::uint32_t kMaxPlanAttempt = 1000;
inline constexpr std::uint32_t kMaxPlannerLoad = 10001;
inline constexpr double kMaxPlannerHeartbeatPeriod = 100.0;

std::optional<std::string> validate(const mato_msg_RobotState& msg);
std::optional<std::string> validate(const mato_msg_JointCommand& msg);
std::optional<std::string> validate(const mato_msg_EStop& msg);
std::optional<std::string> validate(const mato_msg_ArmRequest& msg);
std::optional<std::string> validate(const mato_msg_PlanRequest& msg);
std::optional<std::string> validate(const mato_msg_PlanStatus& msg);
std::optional<std::string> validate(const mato_msg_Trajectory& msg);
std::optional<std::string> validate(const mato_msg_CentroidalReference& msg);
std::optional<std::string> validate(const mato_msg_WholeBodyReference& msg);
std::optional<std::string> validate(const mato_msg_ControllerStatus& msg);
std::optional<std::string> validate(const mato_msg_GatewayStatus& msg);
std::optional<std::string> validate(const mato_msg_ExecutionRequest& msg);
std::optional<std::string> validate(const mato_msg_PlanCancel& msg);
std::optional<std::string> validate(const mato_msg_WorkerStatus& msg);
std::optional<std::string> validate(const mato_msg_PlannerStatus& msg);
std::optional<std::string> validate(const mato_msg_PlanClaim& msg);
std::optional<std::string> validate(const mato_msg_SimControl& msg);
std::optional<std::string> validate(const mato_msg_SimStatus& msg);

// Throws mato::Error with validate()'s message.
template <Message T>
void ensure_valid(const T& msg) {
  if (std::optional<std::string> error = validate(msg)) throw Error(*error);
}

}  // namespace mato::dds
