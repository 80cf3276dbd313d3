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
inline constexpr double kMaxHeartbeatPeriod =
    100.0;  // s, of planners (PlannerStatus) and workers (WorkerStatus)
// Status ranges (docs/dds.md, "Validation"): far outside what a running service reports, far
// inside what breaks a reader's arithmetic. A counter since start stays exact in a double up
// to 2^53, 28,000 years of events at 10 kHz; a duration in a status (time into a plan or a
// simulation, a solve, a loop's latency) is under a year; a plan iterates at most mato-cen's
// ceiling of max_iterations; a QP of the real-time controller that took a million iterations
// would have taken seconds.
inline constexpr std::uint64_t kMaxStatusCount = std::uint64_t{1} << 53;
inline constexpr double kMaxStatusSeconds = 365 * 24 * 3600.0;
inline constexpr std::int64_t kMaxStatusNs = std::int64_t{365} * 24 * 3600 * 1'000'000'000;
inline constexpr std::uint32_t kMaxConsensusIterations = mato_msg_MAX_REPORTED_ITERATIONS;
inline constexpr std::uint32_t kMaxQpIterations = 1'000'000;
inline constexpr double kMaxStatusDistance =
    1e5;  // m: a CoM error (positions are within 1e4 m of the origin)
inline constexpr double kMaxResidual =
    1e12;  // a consensus residual (m, m, kg m^2/s, rad summed over knots)
inline constexpr double kMaxRealTimeFactor = 1e6;  // mato-sim's sim time over wall time
inline constexpr double kMaxGravity =
    100.0;  // m/s^2: mato-sim's gravity magnitude (SimStatus: each component)

std::optional<std::string> validate(const mato_msg_RobotState& msg);
std::optional<std::string> validate(const mato_msg_JointCommand& msg);
std::optional<std::string> validate(const mato_msg_EStop& msg);
std::optional<std::string> validate(const mato_msg_ArmRequest& msg);
std::optional<std::string> validate(const mato_msg_PlanRequest& msg);
// Only the whole-body limits of PlanRequest.options (force_rate, swing_clearance, each with its
// flag): what a request that names a catalog motion may set on it.
std::optional<std::string> validate_wholebody_limits(const mato_msg_PlanOptions& options);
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
template <Message T> void ensure_valid(const T& msg) {
  if (std::optional<std::string> error = validate(msg)) throw Error(*error);
}

}  // namespace mato::dds
