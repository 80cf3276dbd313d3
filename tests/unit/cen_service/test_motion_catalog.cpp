// mato-cen's motions by name (services/cen/motion_catalog.hpp): a request naming a shipped motion
// gets the file's spec, with the iterations and the whole-body limits the request sets; a bad
// limit is refused naming the field.
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mato/core/error.hpp"
#include "mato/dds/sample.hpp"
#include "motion_catalog.hpp"

namespace mato::planning {
namespace {

using ::testing::HasSubstr;

const std::string kDeploy = MATO_DEPLOY_DIR;

dds::Sample<mato_msg_PlanRequest> named(const char* motion) {
  dds::Sample<mato_msg_PlanRequest> msg;
  dds::assign(msg->motion, motion);
  return msg;
}

TEST(CenMotionCatalog, ANamedRequestTakesItsIterationsAndWholeBodyLimits) {
  const MotionCatalog catalog(kDeploy + "/motions", kDeploy + "/robots");
  auto msg = named("twisting_jump");
  ASSERT_TRUE(names_a_motion(*msg));
  const motion::MotionSpec plain = catalog.load(*msg);
  EXPECT_EQ(plain.name, "twisting_jump");
  EXPECT_FALSE(plain.options.force_rate.has_value());
  EXPECT_FALSE(plain.options.swing_clearance.has_value());
  msg->options.consensus_iterations = 2;
  msg->options.has_force_rate = true;
  msg->options.force_rate = 0.0;  // set, and zero: off whatever the planner's default
  msg->options.has_swing_clearance = true;
  msg->options.swing_clearance = 0.015;
  const motion::MotionSpec set = catalog.load(*msg);
  EXPECT_EQ(set.options.consensus_iterations, 2);
  EXPECT_EQ(set.options.force_rate, 0.0);
  EXPECT_EQ(set.options.swing_clearance, 0.015);
}

TEST(CenMotionCatalog, ABadWholeBodyLimitIsRefusedByName) {
  const MotionCatalog catalog(kDeploy + "/motions", kDeploy + "/robots");
  auto msg = named("twisting_jump");
  msg->options.has_force_rate = true;
  msg->options.force_rate = std::numeric_limits<double>::quiet_NaN();
  try {
    catalog.load(*msg);
    FAIL() << "a NaN force_rate was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("PlanRequest.options.force_rate is NaN"));
  }
  msg = named("twisting_jump");
  msg->options.swing_clearance = 0.02;  // without its flag it would be dropped
  try {
    catalog.load(*msg);
    FAIL() << "a swing_clearance without its flag was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("has_swing_clearance is false"));
  }
}

}  // namespace
}  // namespace mato::planning
