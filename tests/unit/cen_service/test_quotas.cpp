// mato-cen's quotas as pure logic (the same over DDS: tests/system/planner_quotas.cpp): a
// request's iterations and knots against max_iterations / max_knots, one client's share of the
// queue (client_queue), and the ranges of the config's numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>

#include "cen_config.hpp"
#include "mato/core/error.hpp"
#include "plan_book.hpp"
#include "request_limits.hpp"

namespace mato::cen_service {
namespace {

using ::testing::HasSubstr;

motion::MotionSpec spec(double duration, int iterations) {
  motion::MotionSpec s;
  s.name = "m";
  s.duration = duration;
  s.options.consensus_iterations = iterations;
  return s;
}

TEST(RequestLimits, IterationsAboveTheMaximumAreRefusedWithTheRange) {
  const RequestLimits limits{16, 1024};
  EXPECT_FALSE(requested_iterations_over_limit(0, limits));  // 0: the named motion's own
  EXPECT_FALSE(requested_iterations_over_limit(16, limits));
  EXPECT_EQ(
      requested_iterations_over_limit(2147483647u, limits),
      "PlanRequest.options.consensus_iterations = 2147483647 is outside 1..16 (mato-cen max_iterations)");
  EXPECT_EQ(
      requested_iterations_over_limit(4294967295u, limits),
      "PlanRequest.options.consensus_iterations = 4294967295 is outside 1..16 (mato-cen max_iterations)");
  EXPECT_FALSE(spec_over_limits(spec(1.0, 16), limits));
  EXPECT_EQ(spec_over_limits(spec(1.0, 17), limits),
            "motion 'm': consensus_iterations = 17 is outside 1..16 (mato-cen max_iterations)");
}

TEST(RequestLimits, KnotsAboveTheMaximumAreRefused) {
  const RequestLimits limits{16, 101};
  EXPECT_FALSE(spec_over_limits(spec(1.0, 3), limits));  // 101 knots
  EXPECT_EQ(
      spec_over_limits(spec(1.01, 3), limits),
      "motion 'm': 102 knots (1.01 s at time_step 0.01 s) is more than the 101 allowed (mato-cen max_knots)");
}

TEST(PlanBook, OneClientHasAShareOfTheQueueAndOthersStillGetIn) {
  PlanBook book(8, 3);
  std::uint64_t id = 1;
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(book.admit(id++, spec(1.0, 1), "a", 0, ""), PlanBook::Admission::Queued);
  EXPECT_EQ(book.admit(id++, spec(1.0, 1), "a", 0, ""), PlanBook::Admission::ClientShareFull);
  EXPECT_EQ(book.admit(id++, spec(1.0, 1), "b", 0, ""), PlanBook::Admission::Queued);
  EXPECT_EQ(book.queued().size(), 4u);
  // A plan of `a` leaving the queue (it runs) gives `a` its place back.
  ASSERT_TRUE(book.next(std::chrono::milliseconds(0)));
  EXPECT_EQ(book.admit(id++, spec(1.0, 1), "a", 0, ""), PlanBook::Admission::Queued);
  // The whole queue stays bounded by max_queue whatever the clients.
  for (const char* client : {"c", "d", "e", "g"})
    EXPECT_EQ(book.admit(id++, spec(1.0, 1), client, 0, ""), PlanBook::Admission::Queued);
  EXPECT_EQ(book.admit(id++, spec(1.0, 1), "f", 0, ""), PlanBook::Admission::QueueFull);
  EXPECT_EQ(book.queued().size(), 8u);
}

TEST(PlanBook, OnlyTheLastFinishedIdsAreRemembered) {
  PlanBook book(8, 8, 3);
  for (std::uint64_t id = 1; id <= 5; ++id) {
    ASSERT_TRUE(book.hold(id, HeldRequest{}));
    ASSERT_TRUE(book.take_held(id));  // refused at once: finished
  }
  EXPECT_FALSE(book.known(1));  // forgotten: a flood of ids does not grow the book
  EXPECT_FALSE(book.known(2));
  for (std::uint64_t id = 3; id <= 5; ++id) EXPECT_TRUE(book.known(id)) << id;
  EXPECT_FALSE(book.hold(5, HeldRequest{}));  // a remembered id is still planned once
  ASSERT_EQ(book.admit(9, spec(1.0, 1), "a", 0, ""), PlanBook::Admission::Queued);
  for (std::uint64_t id = 10; id <= 14; ++id) {  // more finish meanwhile
    book.hold(id, HeldRequest{});
    book.take_held(id);
  }
  EXPECT_TRUE(book.known(9)) << "a queued plan is never forgotten";
}

std::string config_error(const std::string& text) {
  const std::string path =
      (std::filesystem::path(::testing::TempDir()) / "mato_cen_quota.yaml").string();
  std::ofstream(path) << "robots: .\n" << text;
  try {
    validate(load_cen_config(path));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CenConfig, QuotasHaveRanges) {
  EXPECT_EQ(config_error("client_queue: 64\nmax_iterations: 64\nmax_knots: 1024\n"), "");
  EXPECT_THAT(config_error("client_queue: 65\n"),
              HasSubstr("client_queue: must be in 1..64, got 65"));
  EXPECT_THAT(config_error("max_queue: 8\nclient_queue: 9\n"),
              HasSubstr("client_queue: must be in 1..8, got 9"));
  EXPECT_THAT(config_error("max_iterations: 0\n"),
              HasSubstr("max_iterations: must be in 1..64, got 0"));
  EXPECT_THAT(config_error("max_knots: 1025\n"),
              HasSubstr("max_knots: must be in 2..1024, got 1025"));
  EXPECT_THAT(config_error("worker_wait: 1e12\n"),
              HasSubstr("worker_wait: must be in [0, 86400] s"));
}

TEST(CenConfig, ValidateChecksTheRangesOfEveryTime) {
  CenConfig c;
  c.robots_dir = ".";
  validate(c);
  c.worker_timeout = 1e12;  // as a command line could set it before it had a range
  EXPECT_THROW(validate(c), Error);
  c.worker_timeout = 3.0;
  c.client_queue = c.max_queue + 1;
  EXPECT_THROW(validate(c), Error);
}

}  // namespace
}  // namespace mato::cen_service
