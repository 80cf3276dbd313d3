#include "motion_catalog.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "mato/core/error.hpp"
#include "mato/dds/convert_plan.hpp"
#include "mato/dds/sample.hpp"

namespace mato::planning {

bool names_a_motion(const mato_msg_PlanRequest& msg) {
  if (msg.duration_ns != 0) return false;
  for (const auto& leg : msg.contacts)
    if (leg.stance._length != 0) return false;
  return true;
}

MotionCatalog::MotionCatalog(std::string motions_dir, std::string robots_dir)
    : catalog_(std::move(motions_dir), std::move(robots_dir)) {}

std::vector<std::string> MotionCatalog::known() const { return catalog_.known(); }

motion::MotionSpec MotionCatalog::load(const mato_msg_PlanRequest& msg) const {
  ensure(std::memchr(msg.motion, '\0', sizeof msg.motion) != nullptr,
         "PlanRequest.motion is not NUL-terminated");
  const std::string name(dds::text_of(msg.motion));
  ensure(!name.empty(), "PlanRequest names no motion (motion is empty and duration_ns is 0)");
  ensure(!catalog_.motions_dir().empty(),
         "unknown motion '{}' (this mato-cen plans no motion by name: no motions directory)", name);
  motion::MotionSpec spec = catalog_.load(name);
  // Passed on as asked (the planner's own limit refuses too many, naming it), not trimmed.
  if (msg.options.consensus_iterations > 0)
    spec.options.consensus_iterations = static_cast<int>(
        std::min<std::uint32_t>(msg.options.consensus_iterations, std::numeric_limits<int>::max()));
  // The whole-body limits the request sets for this plan (PlanRequest.options), checked.
  dds::apply_wholebody_limits(msg.options, spec.options);
  return spec;
}

}  // namespace mato::planning
