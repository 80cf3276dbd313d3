#pragma once
// PlanRequest samples <-> mato::motion::MotionSpec, and PlanStatus residuals <->
// motion::ConsensusResiduals. Times travel as int64 nanoseconds (see convert_trajectory.hpp).
#include <cstdint>

#include "mato/dds/sample.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/residuals.hpp"

namespace mato::dds {

// Fails (mato::Error) when the spec does not fit the message's bounds (names, counts).
Sample<mato_msg_PlanRequest> to_msg(const motion::MotionSpec& spec, std::uint64_t plan_id);
// Validates first, then builds the spec (which checks the contact schedule against the knot
// grid); a bad request throws mato::Error naming the field.
motion::MotionSpec from_msg(const mato_msg_PlanRequest& msg);
// Puts the whole-body limits the options set (has_force_rate, has_swing_clearance) into
// `options`, after validate_wholebody_limits (throws mato::Error naming the field).
void apply_wholebody_limits(const mato_msg_PlanOptions& msg, motion::MotionOptions& options);

mato_msg_Residuals to_msg(const motion::ConsensusResiduals& residuals);
motion::ConsensusResiduals from_msg(const mato_msg_Residuals& msg);

}  // namespace mato::dds
