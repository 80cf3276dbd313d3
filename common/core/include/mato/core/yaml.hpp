#pragma once
// YAML access that always knows where it is: every error names the file, the line and the
// dotted path of the field (e.g. "twisting_jump.yaml:14: contacts.FR[1].end: expected a number").
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "mato/core/error.hpp"

namespace mato {

class YamlNode {
 public:
  // Parses a file; a syntax error names file, line and column.
  static YamlNode load_file(const std::string& path);
  // Parses text; `source` names it in errors.
  static YamlNode load_string(const std::string& text, const std::string& source);

  // Required mapping entry: fails naming the missing key.
  YamlNode operator[](const std::string& key) const;
  // Entry that may be absent.
  std::optional<YamlNode> find(const std::string& key) const;
  bool has(const std::string& key) const;

  // Sequence access.
  std::size_t size() const;
  YamlNode at(std::size_t index) const;
  std::vector<YamlNode> elements() const;
  // Mapping keys in file order.
  std::vector<std::string> keys() const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  // Scalar conversion; fails naming the field and the expected type. Doubles must be finite.
  template <typename T> T as() const;
  // Sequence of numbers of an exact length (0 = any length).
  std::vector<double> as_doubles(std::size_t expected_size = 0) const;

  template <typename T> T get(const std::string& key) const {
    return (*this)[key].template as<T>();
  }
  template <typename T> T get_or(const std::string& key, T fallback) const {
    auto child = find(key);
    return child ? child->template as<T>() : fallback;
  }

  // Fails if the mapping holds a key outside `allowed` (catches typos such as "durtion").
  void expect_only_keys(const std::vector<std::string>& allowed) const;

  // "file:line: path" for messages.
  std::string where() const;
  const std::string& path() const { return path_; }
  const YAML::Node& raw() const { return node_; }

  template <typename... Args>
  [[noreturn]] void fail_here(fmt::format_string<Args...> format, Args&&... args) const {
    throw Error(where() + ": " + fmt::format(format, std::forward<Args>(args)...));
  }

 private:
  YamlNode(YAML::Node node, std::shared_ptr<const std::string> source, std::string path)
      : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}
  [[noreturn]] void fail_type(const char* expected) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> source_;
  std::string path_;
};

}  // namespace mato
