#pragma once
// Between the simulator's types and the wire's (via mato::dds's conversions).
#include "mato/dds/convert_robot.hpp"
#include "mato/sim/motor.hpp"
#include "mato/sim/sim_state.hpp"

namespace mato::sim_service {

dds::RobotStateData robot_state_of(const sim::SimState& state);
// A received (already validated) command as the drives' command. Leg modes map one to one.
sim::JointCommand joint_command_of(const dds::JointCommandData& command);

}  // namespace mato::sim_service
