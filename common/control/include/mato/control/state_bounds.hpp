#pragma once
// Ranges a measured robot state must be in before a controller sees it. A state that decodes
// (finite numbers, a unit quaternion: mato::dds::validate) can still be absurd: a joint far
// past its hard stop, a base flying at 100 m/s. Such a state is a sensor or transport fault,
// not the robot; a controller fed it would command torques for a robot that is not there.
//
// The bounds are loose on purpose (beyond them nothing physical explains the number): the
// joint limits of the robot YAML widened by a margin (an estimator's or encoder's error near
// a stop stays inside), velocities a multiple of the motors' limit, base rates far beyond a
// flip's.
#include <optional>
#include <string>
#include <string_view>

#include "mato/control/types.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::control {

struct StateBounds {
  double joint_position_margin = 0.5;  // rad beyond the YAML's [lower, upper]
  double joint_velocity_factor = 3.0;  // x the YAML's velocity limit
  double max_base_speed = 20.0;        // m/s, world-frame linear velocity
  double max_base_rate = 100.0;        // rad/s, world-frame angular velocity (a flip: about 10)
  double max_base_distance = 1e4;      // m from the world origin
};

// Throws mato::Error naming the field if a bound is not finite and positive.
void validate(const StateBounds& bounds);

// The first field outside `bounds` as one sentence in RobotState's field names, e.g.
// "RobotState.joints.position[8] = 3.4 is beyond the limits [-2.7, 2.7] by more than 0.5 rad";
// nullopt if every field is inside. `state.q` and `state.v` are assumed finite.
std::optional<std::string> check_state_bounds(const RobotState& state,
                                              const model::RobotConfig& robot,
                                              const StateBounds& bounds);
// The same for a configuration and velocity named `field` (e.g. "Trajectory.knots[12]": a
// plan's knot must be a state the robot can be in).
std::optional<std::string> check_state_bounds(const ConfigVector& q, const VelocityVector& v,
                                              const model::RobotConfig& robot,
                                              const StateBounds& bounds, std::string_view field);

}  // namespace mato::control
