#include "robot_catalog.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include <spdlog/fmt/fmt.h>
#include <spdlog/fmt/ranges.h>

#include "mato/core/error.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace mato::planning {

namespace {
// Robot names are file stems: refuse anything that could leave the directory.
bool plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
         });
}
}  // namespace

RobotCatalog::RobotCatalog(std::string robots_dir) : dir_(std::move(robots_dir)) {
  ensure(std::filesystem::is_directory(dir_), "robots directory '{}' does not exist", dir_);
}

bool RobotCatalog::known(const std::string& name) const {
  return plain_name(name) &&
         std::filesystem::is_regular_file(std::filesystem::path(dir_) / (name + ".yaml"));
}

std::string RobotCatalog::unknown_robot_reason(const std::string& name) const {
  return fmt::format("unknown robot '{}' (known: {} in {})", name,
                     fmt::join(motion::known_robots(dir_), ", "), dir_);
}

const model::Robot& RobotCatalog::get(const std::string& name) {
  if (auto it = robots_.find(name); it != robots_.end()) return *it->second;
  if (!known(name)) throw Error(unknown_robot_reason(name));
  auto robot = std::make_unique<model::Robot>(
      model::load_robot((std::filesystem::path(dir_) / (name + ".yaml")).string()));
  return *robots_.emplace(name, std::move(robot)).first->second;
}

std::string default_process_name() {
  char host[64] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "localhost");
  return fmt::format("{}/{}", host, static_cast<long>(getpid()));
}

}  // namespace mato::planning
