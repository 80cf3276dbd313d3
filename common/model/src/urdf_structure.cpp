#include "urdf_structure.hpp"

#include <set>

#include <tinyxml.h>

#include "mato/core/error.hpp"

namespace mato::model::detail {

namespace {

std::string attribute(const TiXmlElement* element, const char* name, const std::string& source,
                      const char* what) {
  const char* value = element->Attribute(name);
  if (value == nullptr || *value == '\0') {
    fail("{}:{}: <{}> has no '{}' attribute", source, element->Row(), what, name);
  }
  return value;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

}  // namespace

UrdfStructure read_urdf_structure(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    fail("{}:{}: XML error: {}", source, doc.ErrorRow(), doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  ensure(robot != nullptr, "{}: no <robot> element", source);

  UrdfStructure out;
  std::vector<std::string> links;
  std::map<std::string, int> link_lines;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    const std::string name = attribute(e, "name", source, "link");
    if (!link_lines.emplace(name, e->Row()).second) {
      fail("{}:{}: link '{}' is defined twice (first at line {})", source, e->Row(), name,
           link_lines[name]);
    }
    links.push_back(name);
  }
  ensure(!links.empty(), "{}: the URDF has no links", source);

  std::map<std::string, std::string> parent_joint;  // child link -> joint
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    UrdfJointEntry joint;
    joint.name = attribute(e, "name", source, "joint");
    joint.line = e->Row();
    const TiXmlElement* parent = e->FirstChildElement("parent");
    const TiXmlElement* child = e->FirstChildElement("child");
    if (parent == nullptr || child == nullptr) {
      fail("{}:{}: joint '{}' needs <parent link=...> and <child link=...>", source, joint.line,
           joint.name);
    }
    joint.parent = attribute(parent, "link", source, "parent");
    joint.child = attribute(child, "link", source, "child");
    for (const std::string* link : {&joint.parent, &joint.child}) {
      if (!link_lines.contains(*link)) {
        fail("{}:{}: joint '{}' refers to link '{}', which is not defined", source, joint.line,
             joint.name, *link);
      }
    }
    if (out.joints.contains(joint.name)) {
      fail("{}:{}: joint '{}' is defined twice (first at line {})", source, joint.line, joint.name,
           out.joints[joint.name].line);
    }
    if (const auto it = parent_joint.find(joint.child); it != parent_joint.end()) {
      fail("{}:{}: the URDF is not a tree: link '{}' has two parent joints, '{}' (line {}) and "
           "'{}'", source, joint.line, joint.child, it->second, out.joints[it->second].line,
           joint.name);
    }
    parent_joint[joint.child] = joint.name;
    out.child_joints[joint.parent].push_back(joint.name);
    out.joints[joint.name] = joint;
  }

  std::vector<std::string> roots;
  for (const auto& link : links) {
    if (!parent_joint.contains(link)) roots.push_back(link);
  }
  if (roots.empty()) fail("{}: the URDF is not a tree: every link has a parent (a cycle)", source);
  if (roots.size() > 1) {
    fail("{}: the URDF is not a single tree: {} root links ({}); connect them with joints",
         source, roots.size(), join(roots));
  }
  out.root = roots.front();

  // Every link must hang from the root (a cycle elsewhere would leave links unreachable).
  std::set<std::string> reached{out.root};
  std::vector<std::string> stack{out.root};
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    for (const auto& j : out.child_joints[link]) {
      if (reached.insert(out.joints[j].child).second) stack.push_back(out.joints[j].child);
    }
  }
  if (reached.size() != links.size()) {
    std::vector<std::string> lost;
    for (const auto& link : links) {
      if (!reached.contains(link)) lost.push_back(link);
    }
    fail("{}: the URDF is not a tree: links {} are not connected to the root '{}' (a cycle)",
         source, join(lost), out.root);
  }
  return out;
}

}  // namespace mato::model::detail
