#include "mato/core/yaml.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <spdlog/fmt/ranges.h>

namespace mato {

YamlNode YamlNode::load_file(const std::string& path) {
  std::ifstream in(path);
  ensure(in.good(), "{}: cannot open file", path);
  try {
    return YamlNode(YAML::LoadFile(path), std::make_shared<const std::string>(path), "");
  } catch (const YAML::Exception& e) {
    fail("{}:{}:{}: YAML syntax error: {}", path, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

YamlNode YamlNode::load_string(const std::string& text, const std::string& source) {
  try {
    return YamlNode(YAML::Load(text), std::make_shared<const std::string>(source), "");
  } catch (const YAML::Exception& e) {
    fail("{}:{}:{}: YAML syntax error: {}", source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

std::string YamlNode::where() const {
  std::string location = *source_;
  const YAML::Mark mark = node_.Mark();
  if (!mark.is_null()) location.append(":").append(std::to_string(mark.line + 1));
  if (!path_.empty()) location.append(": ").append(path_);
  return location;
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  if (!node_.IsMap()) return std::nullopt;
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) return std::nullopt;
  return YamlNode(child, source_, path_.empty() ? key : fmt::format("{}.{}", path_, key));
}

bool YamlNode::has(const std::string& key) const { return find(key).has_value(); }

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail_type("a mapping");
  auto child = find(key);
  if (!child) fail_here("missing required field '{}'", key);
  return *child;
}

std::size_t YamlNode::size() const {
  if (!node_.IsSequence()) fail_type("a sequence");
  return node_.size();
}

YamlNode YamlNode::at(std::size_t index) const {
  if (index >= size()) fail_here("index {} out of range (size {})", index, size());
  return YamlNode(node_[index], source_, fmt::format("{}[{}]", path_, index));
}

std::vector<YamlNode> YamlNode::elements() const {
  std::vector<YamlNode> out;
  const std::size_t n = size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(i));
  return out;
}

std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) fail_type("a mapping");
  std::vector<std::string> out;
  for (const auto& entry : node_) out.push_back(entry.first.as<std::string>());
  return out;
}

void YamlNode::expect_only_keys(const std::vector<std::string>& allowed) const {
  for (const auto& key : keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      fail_here("unknown field '{}' (allowed: {})", key, fmt::join(allowed, ", "));
    }
  }
}

void YamlNode::fail_type(const char* expected) const { fail_here("expected {}", expected); }

template <> double YamlNode::as<double>() const {
  if (!node_.IsScalar()) fail_type("a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value)) fail_type("a number");
  if (!std::isfinite(value)) fail_here("expected a finite number, got '{}'", node_.Scalar());
  return value;
}

template <> int YamlNode::as<int>() const {
  if (!node_.IsScalar()) fail_type("an integer");
  int value = 0;
  if (!YAML::convert<int>::decode(node_, value)) fail_type("an integer");
  return value;
}

template <> bool YamlNode::as<bool>() const {
  if (!node_.IsScalar()) fail_type("true or false");
  bool value = false;
  if (!YAML::convert<bool>::decode(node_, value)) fail_type("true or false");
  return value;
}

template <> std::string YamlNode::as<std::string>() const {
  if (!node_.IsScalar()) fail_type("a string");
  return node_.Scalar();
}

std::vector<double> YamlNode::as_doubles(std::size_t expected_size) const {
  if (!node_.IsSequence()) fail_type("a sequence of numbers");
  if (expected_size != 0 && node_.size() != expected_size) {
    fail_here("expected {} numbers, got {}", expected_size, node_.size());
  }
  std::vector<double> out;
  for (const auto& element : elements()) out.push_back(element.as<double>());
  return out;
}

}  // namespace mato
