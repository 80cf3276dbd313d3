#pragma once
// Trajectory samples <-> mato::motion::Trajectory. Knot times travel as int64 nanoseconds, so
// a time comes back as the double nearest to a whole number of nanoseconds (within 0.5 ns of
// the original); every other quantity comes back bit for bit.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mato/dds/sample.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::dds {

// joint_names: the robot's joint names in JointState order, or empty when not known.
Sample<mato_msg_Trajectory> to_msg(const motion::Trajectory& trajectory, std::uint64_t plan_id,
                                   std::span<const std::string> joint_names = {});
// Validates first; a bad sample throws mato::Error naming the field.
motion::Trajectory from_msg(const mato_msg_Trajectory& msg);
// The joint names a Trajectory sample carries (empty when the sender did not know them).
std::vector<std::string> joint_names_of(const mato_msg_Trajectory& msg);

}  // namespace mato::dds
