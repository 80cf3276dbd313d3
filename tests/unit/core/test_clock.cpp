#include <gtest/gtest.h>

#include "mato/core/clock.hpp"

TEST(Clock, MonotonicNeverGoesBack) {
  auto previous = mato::monotonic_ns();
  for (int i = 0; i < 1000; ++i) {
    const auto now = mato::monotonic_ns();
    ASSERT_GE(now, previous);
    previous = now;
  }
}

TEST(Clock, SecondsRoundTrip) {
  EXPECT_EQ(mato::to_nanoseconds(2.4), 2'400'000'000);
  EXPECT_DOUBLE_EQ(mato::to_seconds(mato::to_nanoseconds(0.001)), 0.001);
  EXPECT_EQ(mato::to_nanoseconds(-0.5), -500'000'000);
}
