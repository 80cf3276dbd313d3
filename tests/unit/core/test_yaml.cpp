#include <gtest/gtest.h>

#include "mato/core/yaml.hpp"

using mato::Error;
using mato::YamlNode;

namespace {
std::string message_of(const auto& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Yaml, ReadsNestedValues) {
  const auto doc = YamlNode::load_string("a:\n  b: 2.5\n  c: [1, 2, 3]\n  name: x\n", "t.yaml");
  EXPECT_DOUBLE_EQ(doc["a"].get<double>("b"), 2.5);
  EXPECT_EQ(doc["a"]["c"].as_doubles(3).size(), 3u);
  EXPECT_EQ(doc["a"].get<std::string>("name"), "x");
  EXPECT_EQ(doc["a"].get_or<int>("missing", 7), 7);
}

TEST(Yaml, MissingFieldNamesFileLineAndPath) {
  const auto doc = YamlNode::load_string("a:\n  b: 1\n", "spec.yaml");
  const auto msg = message_of([&] { doc["a"].get<double>("c"); });
  EXPECT_NE(msg.find("spec.yaml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'c'"), std::string::npos) << msg;
}

TEST(Yaml, WrongTypeNamesField) {
  const auto doc = YamlNode::load_string("a:\n  b: hello\n", "spec.yaml");
  const auto msg = message_of([&] { doc["a"].get<double>("b"); });
  EXPECT_NE(msg.find("a.b"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a number"), std::string::npos) << msg;
}

TEST(Yaml, RejectsNonFiniteNumbers) {
  const auto doc = YamlNode::load_string("x: .nan\n", "s.yaml");
  EXPECT_THROW(doc.get<double>("x"), Error);
}

TEST(Yaml, SyntaxErrorNamesLine) {
  const auto msg = message_of([] { YamlNode::load_string("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_NE(msg.find("bad.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("syntax"), std::string::npos) << msg;
}

TEST(Yaml, SequenceLengthChecked) {
  const auto doc = YamlNode::load_string("v: [1, 2]\n", "s.yaml");
  const auto msg = message_of([&] { doc["v"].as_doubles(3); });
  EXPECT_NE(msg.find("expected 3 numbers, got 2"), std::string::npos) << msg;
}

TEST(Yaml, UnknownKeysAreReported) {
  const auto doc = YamlNode::load_string("durtion: 1\n", "s.yaml");
  const auto msg = message_of([&] { doc.expect_only_keys({"duration"}); });
  EXPECT_NE(msg.find("unknown field 'durtion'"), std::string::npos) << msg;
}

TEST(Yaml, MissingFileIsClearError) {
  const auto msg = message_of([] { YamlNode::load_file("/nonexistent/x.yaml"); });
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}
