#pragma once
// The samples system tests send: pseudo-random but a pure function of their key, so the
// receiving process rebuilds what it should have got and compares bit for bit.
#include <cstdint>

#include "mato/dds/sample.hpp"

namespace mato::test {

// A trajectory of `knots` knots at 10 ms, content from plan_id (header left zero).
dds::Sample<mato_msg_Trajectory> make_trajectory(std::uint64_t plan_id, std::uint32_t knots);
// The RobotState with sequence number `seq` (stamp left zero).
mato_msg_RobotState make_robot_state(std::uint64_t seq);

}  // namespace mato::test
