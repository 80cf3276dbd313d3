#include "request_limits.hpp"

#include <fmt/format.h>

namespace mato::cen_service {

std::optional<std::string> requested_iterations_over_limit(std::uint32_t requested,
                                                           const RequestLimits& limits) {
  if (requested <= static_cast<std::uint32_t>(limits.max_iterations)) return std::nullopt;
  return fmt::format(
      "PlanRequest.options.consensus_iterations = {} is outside 1..{} (mato-cen max_iterations)",
      requested, limits.max_iterations);
}

std::optional<std::string> spec_over_limits(const motion::MotionSpec& spec,
                                            const RequestLimits& limits) {
  const int iterations = spec.options.consensus_iterations;
  if (iterations < 1 || iterations > limits.max_iterations)
    return fmt::format(
        "motion '{}': consensus_iterations = {} is outside 1..{} (mato-cen max_iterations)",
        spec.name, iterations, limits.max_iterations);
  const int knots = spec.knot_count();
  if (knots > limits.max_knots)
    return fmt::format(
        "motion '{}': {} knots ({} s at time_step {} s) is more than the {} allowed (mato-cen max_knots)",
        spec.name, knots, spec.duration, spec.options.time_step, limits.max_knots);
  return std::nullopt;
}

}  // namespace mato::cen_service
