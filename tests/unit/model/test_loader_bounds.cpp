// Robot files that are too big, too deep or hold numbers the model cannot use: refused with an
// error naming the file, the field or bound, and the count; never a crash or a hang.
#include <limits>
#include <string>

#include "test_support.hpp"

namespace mato::model::test {
namespace {

const std::string kInertial =
    "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.025\"/>"
    "</inertial>";

std::string link(const std::string& name, const std::string& inner = kInertial) {
  return "<link name=\"" + name + "\">" + inner + "</link>";
}
std::string joint(
    const std::string& name, const std::string& parent, const std::string& child,
    const std::string& limit = "lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"10\"",
    const std::string& origin = "xyz=\"0 0 0.1\" rpy=\"0 0 0\"") {
  return "<joint name=\"" + name + "\" type=\"revolute\"><origin " + origin + "/><parent link=\"" +
         parent + "\"/><child link=\"" + child + "\"/><axis xyz=\"0 1 0\"/><limit " + limit +
         "/></joint>";
}
std::string robot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

// A chain of `links` links: l0 - j1 - l1 - ... (every joint revolute).
std::string chain(int links) {
  std::string body = link("l0");
  body.reserve(static_cast<std::size_t>(links) * 400);
  for (int i = 1; i < links; ++i)
    body += link("l" + std::to_string(i)) +
            joint("j" + std::to_string(i), "l" + std::to_string(i - 1), "l" + std::to_string(i));
  return robot(body);
}

std::string error_of(const std::string& xml) {
  return message_of([&] { build_model_from_string(xml, "gen.urdf"); });
}

void expect_in(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
}

TEST(LoaderBounds, ShortChainLoads) {
  EXPECT_EQ(build_model_from_string(chain(10), "gen.urdf").nv, 6 + 9);
}

TEST(LoaderBounds, LongChainIsRefusedByTheLinkCount) {
  const std::string msg = error_of(chain(100'000));  // recursed to a SIGSEGV before
  expect_in(msg, "gen.urdf");
  expect_in(msg, "100000 links");
  expect_in(msg, "limit of 256 links");
}

TEST(LoaderBounds, JointCountIsBounded) {
  // 257 joints on 200 links: refused by the joint count (the tree check would come later).
  std::string body;
  for (int i = 0; i < 200; ++i) body += link("l" + std::to_string(i));
  for (int i = 0; i < 257; ++i)
    body += joint("j" + std::to_string(i), "l0", "l" + std::to_string(1 + i % 199));
  const std::string msg = error_of(robot(body));
  expect_in(msg, "257 joints");
  expect_in(msg, "limit of 256 joints");
}

TEST(LoaderBounds, DeepTreeIsRefusedByTheDepth) {
  const std::string msg = error_of(chain(100));
  expect_in(msg, "gen.urdf");
  expect_in(msg, "deeper than 64");
  expect_in(msg, "tree depth");
}

TEST(LoaderBounds, DeeplyNestedXmlIsRefusedBeforeParsing) {
  std::string xml = "<robot name=\"r\">" + link("a");
  for (int i = 0; i < 200'000; ++i) xml += "<x>";  // TinyXML recursed to a SIGSEGV on this
  for (int i = 0; i < 200'000; ++i) xml += "</x>";
  xml += "</robot>";
  const std::string msg = error_of(xml);
  expect_in(msg, "gen.urdf");
  expect_in(msg, "nested more than 64 deep");
}

TEST(LoaderBounds, InvertedJointLimitsAreRefused) {
  const std::string msg = error_of(
      robot(link("a") + link("b") +
            joint("knee", "a", "b", "lower=\"1\" upper=\"-1\" effort=\"10\" velocity=\"10\"")));
  expect_in(msg, "gen.urdf");
  expect_in(msg, "joint 'knee'");
  expect_in(msg, "inverted");
}

TEST(LoaderBounds, NonFiniteNumbersAreRefusedNamingTheField) {
  struct Case {
    std::string xml, field;
  };
  const std::string limit = "lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"10\"";
  const Case cases[] = {
      {robot(link("a") + link("b") +
             joint("j", "a", "b", "lower=\"nan\" upper=\"1\" effort=\"10\" velocity=\"10\"")),
       "<limit> lower"},
      {robot(link("a") + link("b") +
             joint("j", "a", "b", "lower=\"-1\" upper=\"inf\" effort=\"10\" velocity=\"10\"")),
       "<limit> upper"},
      {robot(link("a") + link("b") +
             joint("j", "a", "b", "lower=\"-1\" upper=\"1\" effort=\"nan\" velocity=\"10\"")),
       "<limit> effort"},
      {robot(link("a") + link("b") + joint("j", "a", "b", limit, "xyz=\"0 nan 0\" rpy=\"0 0 0\"")),
       "<origin> xyz"},
      {robot(link("a") + link("b") + joint("j", "a", "b", limit, "xyz=\"0 0 0\" rpy=\"0 inf 0\"")),
       "<origin> rpy"},
      {robot(
           link("a") +
           link(
               "b",
               "<inertial><mass value=\"nan\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" "
               "iyz=\"0\" izz=\"0.025\"/></inertial>") +
           joint("j", "a", "b")),
       "<mass> value"},
      {robot(
           link("a") +
           link(
               "b",
               "<inertial><mass value=\"1\"/><inertia ixx=\"inf\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" "
               "iyz=\"0\" izz=\"0.025\"/></inertial>") +
           joint("j", "a", "b")),
       "<inertia> ixx"},
      {robot(
           link("a") +
           link(
               "b",
               "<inertial><origin xyz=\"nan 0 0\"/><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" "
               "ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.025\"/></inertial>") +
           joint("j", "a", "b")),
       "<origin> xyz"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.xml);
    expect_in(msg, "gen.urdf");
    expect_in(msg, c.field);
    expect_in(msg, "not a finite number");
  }
}

}  // namespace
}  // namespace mato::model::test
