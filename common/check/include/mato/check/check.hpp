#pragma once
// Contract: the one call that judges a plan. Runs every check of mato::check on `trajectory`
// (docs/check.md) with the model library's algorithms only (no planner code), and returns a
// CheckReport with one CheckResult per CheckKind, in CheckKind order. Throws mato::Error for a
// plan that cannot be judged at all (another robot than the model, fewer than 2 knots, times
// not increasing, non-finite entries); a plan that can be judged never throws, however bad.
#include "mato/check/check_model.hpp"
#include "mato/check/kinematics.hpp"
#include "mato/check/report.hpp"

namespace mato::check {

// The trajectory's contact flags and knot times against the spec's schedule and grid (the
// count of knots that differ, bound 0).
CheckResult check_schedule(const CheckModel& cm, const motion::Trajectory& trajectory);

CheckReport check_plan(const CheckModel& cm, CheckData& data, const motion::Trajectory& trajectory);

// Convenience: builds the CheckModel and CheckData.
CheckReport check_plan(const model::Robot& robot, const motion::MotionSpec& spec,
                       const motion::Trajectory& trajectory, const CheckBounds& bounds = {});

}  // namespace mato::check
