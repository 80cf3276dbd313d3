#include "urdf_structure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <string>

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

// Bounds on what a robot file may hold (a quadruped has 13 links and 12 movable joints; the
// shipped URDFs nest XML 5 deep and links 5 deep). Beyond them the file is refused before
// anything recurses over it: TinyXML and the model builder recurse per level, and a 100k-deep
// input overflows the stack; the builder's joint ordering is quadratic in the joint count.
constexpr int kMaxXmlDepth = 64;   // nested XML elements
constexpr int kMaxTreeDepth = 64;  // links from the root to the deepest leaf
constexpr std::size_t kMaxLinks = 256;
constexpr std::size_t kMaxJoints = 256;

// The deepest element nesting of `xml`, by a linear scan (no recursion); stops counting at
// kMaxXmlDepth + 1. Comments, CDATA, declarations and processing instructions are skipped.
int xml_depth(const std::string& xml) {
  int depth = 0, deepest = 0;
  std::size_t i = 0;
  auto skip_past = [&](const char* end) {
    const std::size_t at = xml.find(end, i);
    i = at == std::string::npos ? xml.size() : at + std::char_traits<char>::length(end);
  };
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {
      skip_past("-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skip_past("]]>");
    } else if (xml.compare(i, 2, "<?") == 0 || xml.compare(i, 2, "<!") == 0) {
      skip_past(">");
    } else if (xml.compare(i, 2, "</") == 0) {
      --depth;
      skip_past(">");
    } else {
      // An opening tag: past its end, honouring quoted attribute values.
      char quote = 0;
      std::size_t k = i + 1;
      for (; k < xml.size(); ++k) {
        const char c = xml[k];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      const bool self_closing = k < xml.size() && k > i && xml[k - 1] == '/';
      if (!self_closing) deepest = std::max(deepest, ++depth);
      if (deepest > kMaxXmlDepth) return deepest;
      i = k < xml.size() ? k + 1 : xml.size();
    }
  }
  return deepest;
}

// Numeric attributes the model reads, per element. urdfdom reads them with its own parsers,
// which refuse some non-finite values without naming them and read others (an <inertial>'s
// "nan") as 0; here each is checked as written.
bool numeric_attribute(const std::string& element, const std::string& attribute) {
  static const std::map<std::string, std::set<std::string>> kNumeric = {
      {"origin", {"xyz", "rpy"}},
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"axis", {"xyz"}},
      {"limit", {"lower", "upper", "effort", "velocity"}},
      {"dynamics", {"damping", "friction"}},
  };
  const auto it = kNumeric.find(element);
  return it != kNumeric.end() && it->second.contains(attribute);
}

// Every number of those attributes is finite (the nesting is bounded by kMaxXmlDepth already).
void check_numbers(const TiXmlElement* element, const std::string& source) {
  for (const TiXmlElement* e = element->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    for (const TiXmlAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      if (!numeric_attribute(e->ValueStr(), a->Name())) continue;
      std::istringstream words(a->ValueStr());
      for (std::string word; words >> word;) {
        char* end = nullptr;
        const double value = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0' || !std::isfinite(value))
          fail("{}:{}: <{}> {} = '{}': '{}' is not a finite number", source, e->Row(),
               e->ValueStr(), a->Name(), a->ValueStr(), word);
      }
    }
    check_numbers(e, source);
  }
}

}  // namespace

UrdfStructure read_urdf_structure(const std::string& xml, const std::string& source) {
  if (xml_depth(xml) > kMaxXmlDepth)
    fail("{}: XML elements are nested more than {} deep (the limit on XML depth)", source,
         kMaxXmlDepth);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    fail("{}:{}: XML error: {}", source, doc.ErrorRow(), doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  ensure(robot != nullptr, "{}: no <robot> element", source);

  for (const char* element : {"link", "joint"}) {
    std::size_t count = 0;
    for (const TiXmlElement* e = robot->FirstChildElement(element); e != nullptr;
         e = e->NextSiblingElement(element))
      ++count;
    const std::size_t limit = element[0] == 'l' ? kMaxLinks : kMaxJoints;
    if (count > limit)
      fail("{}: {} {}s, more than the limit of {} {}s", source, count, element, limit, element);
  }

  check_numbers(robot, source);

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
      fail(
          "{}:{}: the URDF is not a tree: link '{}' has two parent joints, '{}' (line {}) and "
          "'{}'",
          source, joint.line, joint.child, it->second, out.joints[it->second].line, joint.name);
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
    fail("{}: the URDF is not a single tree: {} root links ({}); connect them with joints", source,
         roots.size(), join(roots));
  }
  out.root = roots.front();

  // Every link must hang from the root (a cycle elsewhere would leave links unreachable).
  // And no deeper than kMaxTreeDepth (the root at depth 1).
  std::set<std::string> reached{out.root};
  std::vector<std::pair<std::string, int>> stack{{out.root, 1}};
  while (!stack.empty()) {
    const auto [link, depth] = stack.back();
    stack.pop_back();
    if (depth > kMaxTreeDepth)
      fail(
          "{}: link '{}' is {} links below the root '{}': the tree is deeper than {} (the limit on tree depth)",
          source, link, depth - 1, out.root, kMaxTreeDepth);
    for (const auto& j : out.child_joints[link]) {
      if (reached.insert(out.joints[j].child).second)
        stack.emplace_back(out.joints[j].child, depth + 1);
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
