#pragma once
// Internal: the link/joint graph of a URDF read straight from its XML, in document order,
// checked to be one tree. urdfdom keeps joints in a name-ordered map and silently accepts a
// link with two parents, so the order and the tree check come from here.
#include <map>
#include <string>
#include <vector>

namespace mato::model::detail {

struct UrdfJointEntry {
  std::string name;
  std::string parent;
  std::string child;
  int line = 0;
};

struct UrdfStructure {
  std::string root;
  // Child joints of each link, in document order.
  std::map<std::string, std::vector<std::string>> child_joints;
  std::map<std::string, UrdfJointEntry> joints;
};

// Throws mato::Error naming `source` (and the line) unless the XML is one tree of links.
UrdfStructure read_urdf_structure(const std::string& xml, const std::string& source);

}  // namespace mato::model::detail
