#pragma once
// The robots a planning service can plan for: one <robot>.yaml (+ the URDF it names) per robot
// in a directory (deploy/robots), loaded on first use and kept. A request for a robot that has
// no file there is refused with the list of those that do.
#include <map>
#include <memory>
#include <string>

#include "mato/model/urdf_loader.hpp"

namespace mato::planning {

class RobotCatalog {
 public:
  explicit RobotCatalog(std::string robots_dir);

  const std::string& directory() const { return dir_; }
  // Throws mato::Error for an unknown robot ("unknown robot 'x' (known: a1, mini_cheetah in
  // deploy/robots)") or a robot whose files do not load. Not thread-safe.
  const model::Robot& get(const std::string& name);
  bool known(const std::string& name) const;
  std::string unknown_robot_reason(const std::string& name) const;

 private:
  std::string dir_;
  std::map<std::string, std::unique_ptr<model::Robot>> robots_;
};

// A name for this process that no other process has at the same time: <host>/<pid>.
std::string default_process_name();

}  // namespace mato::planning
