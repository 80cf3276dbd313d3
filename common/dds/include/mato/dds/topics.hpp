#pragma once
// Every topic between mato's processes: name, type and QoS profile (docs/dds.md has the
// table with publishers and subscribers). The status topics are validated on arrival: a bad
// status never displaces the last good one of its instance.
#include "mato/dds/topic.hpp"

namespace mato::dds::topics {

inline constexpr TopicSpec<mato_msg_RobotState> robot_state{"mato/robot_state",
                                                            profiles::sensor_data};
inline constexpr TopicSpec<mato_msg_JointCommand> joint_command{"mato/joint_command",
                                                                profiles::command};
inline constexpr TopicSpec<mato_msg_EStop> estop{"mato/estop", profiles::latched};
// Arm / disarm the gateway or mato-sim: volatile, so a restarted one never replays an arm.
inline constexpr TopicSpec<mato_msg_ArmRequest> arm{"mato/arm", profiles::command};
inline constexpr TopicSpec<mato_msg_PlanRequest> plan_request{"mato/plan_request",
                                                              profiles::latched};
inline constexpr TopicSpec<mato_msg_PlanStatus> plan_status{"mato/plan_status", profiles::latched,
                                                            Validation::OnArrival};
inline constexpr TopicSpec<mato_msg_Trajectory> trajectory{"mato/trajectory", profiles::latched};
inline constexpr TopicSpec<mato_msg_CentroidalReference> centroidal_reference{
    "mato/centroidal_reference", profiles::latched};
inline constexpr TopicSpec<mato_msg_WholeBodyReference> wholebody_reference{
    "mato/wholebody_reference", profiles::latched};
inline constexpr TopicSpec<mato_msg_ControllerStatus> controller_status{
    "mato/controller_status", profiles::latched, Validation::OnArrival};
inline constexpr TopicSpec<mato_msg_GatewayStatus> gateway_status{
    "mato/gateway_status", profiles::latched, Validation::OnArrival};
// Start / abort a plan on mato-mpc: volatile, so a restarted controller never replays a start.
inline constexpr TopicSpec<mato_msg_ExecutionRequest> execution_request{"mato/execution_request",
                                                                        profiles::command};
inline constexpr TopicSpec<mato_msg_PlanCancel> plan_cancel{"mato/plan_cancel", profiles::latched};
inline constexpr TopicSpec<mato_msg_WorkerStatus> worker_status{
    "mato/worker_status", profiles::latched, Validation::OnArrival};
// The planner fleet: every mato-cen's heartbeat and its claims on plans (docs/planning.md).
inline constexpr TopicSpec<mato_msg_PlannerStatus> planner_status{
    "mato/planner_status", profiles::latched, Validation::OnArrival};
inline constexpr TopicSpec<mato_msg_PlanClaim> plan_claim{"mato/plan_claim", profiles::latched};
// Operator requests to mato-sim: reliable and volatile like commands, but every request counts
// (a reset followed by "step 5" must do both), so both ends queue up to 32.
inline constexpr TopicSpec<mato_msg_SimControl> sim_control{"mato/sim_control",
                                                            {.name = "command_queue",
                                                             .reliability = Reliability::Reliable,
                                                             .durability = Durability::Volatile,
                                                             .history_depth = 32}};
inline constexpr TopicSpec<mato_msg_SimStatus> sim_status{"mato/sim_status", profiles::latched,
                                                          Validation::OnArrival};

}  // namespace mato::dds::topics
