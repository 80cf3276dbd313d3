#pragma once
// Loading and validating motion specs (deploy/motions/*.yaml; format in docs/motion.md). Every
// problem is one mato::Error naming the file, line and field.
#include <string>
#include <vector>

#include "mato/core/yaml.hpp"
#include "mato/motion/motion_spec.hpp"

namespace mato::motion {

// Reads and validates a spec. `robots_dir` holds one <robot>.yaml per known robot (deploy/robots).
// The spec's name defaults to the file's stem.
MotionSpec load_motion_spec(const std::string& path, const std::string& robots_dir);
// Same, from an already parsed document; `default_name` is used when the spec has no `name`.
MotionSpec parse_motion_spec(const YamlNode& root, const std::string& robots_dir,
                             const std::string& default_name);

// Robot names with a <name>.yaml in `robots_dir`, sorted.
std::vector<std::string> known_robots(const std::string& robots_dir);

}  // namespace mato::motion
