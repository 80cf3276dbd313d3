#pragma once
// The size of a plan request against this planner's limits (CenConfig max_iterations,
// max_knots): a request's iterations and knots decide how long it holds the one planner, so a
// request above them is refused at once with the field, the value and the allowed range.
#include <cstdint>
#include <optional>
#include <string>

#include "mato/motion/motion_spec.hpp"

namespace mato::cen_service {

struct RequestLimits {
  int max_iterations = 16;
  int max_knots = 1024;
};

// PlanRequest.options.consensus_iterations as sent (0: the named motion's own count).
std::optional<std::string> requested_iterations_over_limit(std::uint32_t requested,
                                                           const RequestLimits& limits);
// The spec to be planned (a named motion's own iterations included).
std::optional<std::string> spec_over_limits(const motion::MotionSpec& spec,
                                            const RequestLimits& limits);

}  // namespace mato::cen_service
