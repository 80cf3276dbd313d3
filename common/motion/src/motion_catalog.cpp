#include "mato/motion/motion_catalog.hpp"

#include <algorithm>
#include <filesystem>

#include <spdlog/fmt/fmt.h>
#include <spdlog/fmt/ranges.h>

#include "mato/core/error.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace mato::motion {

namespace fs = std::filesystem;

MotionCatalog::MotionCatalog(std::string motions_dir, std::string robots_dir)
    : motions_dir_(std::move(motions_dir)), robots_dir_(std::move(robots_dir)) {}

bool MotionCatalog::is_name(const std::string& text) {
  return !text.empty() && text.find('/') == std::string::npos && !text.ends_with(".yaml");
}

std::vector<std::string> MotionCatalog::known() const {
  std::vector<std::string> names;
  std::error_code ec;
  if (motions_dir_.empty() || !fs::is_directory(motions_dir_, ec)) return names;
  for (const auto& entry : fs::directory_iterator(motions_dir_, ec))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string MotionCatalog::path_of(const std::string& name) const {
  const std::vector<std::string> names = known();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    if (motions_dir_.empty())
      fail("unknown motion '{}' (no motion is known by name: no motions directory)", name);
    fail("unknown motion '{}' (known: {} in {})", name, fmt::join(names, ", "), motions_dir_);
  }
  return (fs::path(motions_dir_) / (name + ".yaml")).string();
}

MotionSpec MotionCatalog::load(const std::string& name) const {
  return load_motion_spec(path_of(name), robots_dir_);
}

}  // namespace mato::motion
