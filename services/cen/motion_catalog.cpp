#include "motion_catalog.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <spdlog/fmt/fmt.h>
#include <spdlog/fmt/ranges.h>

#include "mato/core/error.hpp"
#include "mato/dds/sample.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace mato::planning {

namespace fs = std::filesystem;

bool names_a_motion(const mato_msg_PlanRequest& msg) {
  if (msg.duration_ns != 0) return false;
  for (const auto& leg : msg.contacts)
    if (leg.stance._length != 0) return false;
  return true;
}

MotionCatalog::MotionCatalog(std::string motions_dir, std::string robots_dir)
    : motions_dir_(std::move(motions_dir)), robots_dir_(std::move(robots_dir)) {}

std::vector<std::string> MotionCatalog::known() const {
  std::vector<std::string> names;
  std::error_code ec;
  if (motions_dir_.empty() || !fs::is_directory(motions_dir_, ec)) return names;
  for (const auto& entry : fs::directory_iterator(motions_dir_, ec))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

motion::MotionSpec MotionCatalog::load(const mato_msg_PlanRequest& msg) const {
  ensure(std::memchr(msg.motion, '\0', sizeof msg.motion) != nullptr, "PlanRequest.motion is not NUL-terminated");
  const std::string name(dds::text_of(msg.motion));
  ensure(!name.empty(), "PlanRequest names no motion (motion is empty and duration_ns is 0)");
  const std::vector<std::string> names = known();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    if (motions_dir_.empty()) fail("unknown motion '{}' (this mato-cen plans no motion by name: no motions directory)", name);
    fail("unknown motion '{}' (known: {} in {})", name, fmt::join(names, ", "), motions_dir_);
  }
  motion::MotionSpec spec = motion::load_motion_spec((fs::path(motions_dir_) / (name + ".yaml")).string(), robots_dir_);
  if (msg.options.consensus_iterations > 0)
    spec.options.consensus_iterations = static_cast<int>(std::min<std::uint32_t>(msg.options.consensus_iterations, 64));
  return spec;
}

}  // namespace mato::planning
