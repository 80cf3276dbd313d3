// The campaign figures' statistics, against counts made by hand: pass rates per bin of a
// knob's drawn value, and yaw-error histograms.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "mato/core/error.hpp"
#include "mato/report/campaign_figures.hpp"

namespace mato::report {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(CampaignFigures, PassRateBinsCountTrialsAndPassesPerEqualBin) {
  // Range [0, 4] in 2 bins: [0, 2) holds 0, 1, 1.99 (2 passes); [2, 4] holds 2, 3, 4 (1 pass).
  // The NaN (a knob this trial did not draw) is left out.
  const std::vector<TrialOutcome> outcomes{{0.0, true}, {1.0, false}, {1.99, true}, {2.0, false},
                                           {3.0, true}, {4.0, false}, {kNan, true}};
  const std::vector<RateBin> bins = pass_rate_bins(outcomes, 2);
  ASSERT_EQ(bins.size(), 2u);
  EXPECT_DOUBLE_EQ(bins[0].from, 0.0);
  EXPECT_DOUBLE_EQ(bins[0].to, 2.0);
  EXPECT_DOUBLE_EQ(bins[1].to, 4.0);
  EXPECT_EQ(bins[0].trials, 3);
  EXPECT_EQ(bins[0].passes, 2);
  EXPECT_EQ(bins[1].trials, 3);
  EXPECT_EQ(bins[1].passes, 1);

  const Figure f = pass_rate_figure("rate", "t", "x", outcomes, 2);
  ASSERT_EQ(f.series.size(), 1u);
  EXPECT_EQ(f.series[0].x, (std::vector<double>{1.0, 3.0}));
  EXPECT_NEAR(f.series[0].y[0], 200.0 / 3.0, 1e-12);
  EXPECT_NEAR(f.series[0].y[1], 100.0 / 3.0, 1e-12);
  EXPECT_EQ(f.series[0].title, "3 trials per bin");
}

TEST(CampaignFigures, OneValueIsOneBinAndNoValueNoFigure) {
  const std::vector<RateBin> one = pass_rate_bins({{0.6, true}, {0.6, false}}, 4);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].trials, 2);
  EXPECT_EQ(one[0].passes, 1);
  EXPECT_TRUE(pass_rate_bins({{kNan, true}}, 4).empty());
  EXPECT_TRUE(pass_rate_figure("r", "t", "x", {{kNan, true}}, 4).series.empty());
  EXPECT_THROW(pass_rate_bins({{1.0, true}}, 0), Error);
}

TEST(CampaignFigures, HistogramBinsAlignOnMultiplesOfTheWidth) {
  // Width 2: -3 -> [-4, -2); -0.5 -> [-2, 0); 0 and 1.5 -> [0, 2); 5 -> [4, 6); [2, 4) empty.
  const std::vector<HistogramBin> h = histogram({-3.0, -0.5, 0.0, 1.5, 5.0, kNan}, 2.0);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_DOUBLE_EQ(h.front().from, -4.0);
  EXPECT_DOUBLE_EQ(h.back().to, 6.0);
  const int counts[] = {1, 1, 2, 0, 1};
  int total = 0;
  for (std::size_t b = 0; b < h.size(); ++b) {
    EXPECT_EQ(h[b].count, counts[b]) << b;
    total += h[b].count;
  }
  EXPECT_EQ(total, 5);
  EXPECT_THROW(histogram({1.0}, 0.0), Error);
  EXPECT_TRUE(histogram({kNan}, 1.0).empty());
}

// A diverged flight's yaw error (1e9 deg) must not ask for 5e8 bins: the width grows by a whole
// factor until at most max_bins cover the values, every value is counted, bins stay aligned.
TEST(CampaignFigures, HistogramWidensItsBinsForAHugeSpread) {
  const std::vector<double> values{-3.0, 0.5, 1.2, 1e9};
  const std::vector<HistogramBin> h = histogram(values, 2.0);
  ASSERT_FALSE(h.empty());
  EXPECT_LE(h.size(), static_cast<std::size_t>(kMaxHistogramBins));
  const double width = h.front().to - h.front().from;
  EXPECT_GT(width, 2.0);
  EXPECT_DOUBLE_EQ(std::fmod(width, 2.0), 0.0);             // a whole multiple
  EXPECT_DOUBLE_EQ(std::fmod(h.front().from, width), 0.0);  // aligned on it
  EXPECT_LE(h.front().from, -3.0);
  EXPECT_GT(h.back().to, 1e9);
  int total = 0;
  for (const HistogramBin& b : h) total += b.count;
  EXPECT_EQ(total, 4);
  // Just past the limit: 11 bins of 1 do not fit in 10, so the width doubles.
  const std::vector<HistogramBin> few = histogram({0.5, 10.5}, 1.0, 10);
  ASSERT_EQ(few.size(), 6u);
  EXPECT_DOUBLE_EQ(few.front().to - few.front().from, 2.0);
  EXPECT_THROW(histogram({1.0}, 1.0, 0), Error);
  // Beyond what any width's bins reach: one clear error, not an overflowed size.
  EXPECT_THROW(histogram({-1.7e308, 1.7e308}, 0.5), Error);
  // The yaw figure over the widened bins still counts every trial.
  const Figure f = yaw_error_histogram("yaw", "t", {0.5, 1.0}, {1e9}, 2.0);
  ASSERT_EQ(f.series.size(), 2u);
  double n = 0.0;
  for (const Series& s : f.series)
    for (double y : s.y) n += y;
  EXPECT_EQ(n, 3.0);
  EXPECT_LE(f.series[0].x.size(), static_cast<std::size_t>(kMaxHistogramBins));
}

TEST(CampaignFigures, YawHistogramCountsPassesAndFailuresOverCommonBins) {
  const Figure f = yaw_error_histogram("yaw", "t", {-1.0, 0.5, 0.7, 3.2}, {-9.0, 44.0}, 2.0);
  ASSERT_EQ(f.series.size(), 2u);
  const Series& pass = f.series[0];
  const Series& fail = f.series[1];
  ASSERT_EQ(pass.x.size(), fail.x.size());
  EXPECT_DOUBLE_EQ(pass.x.front(), -9.0);  // the bin [-10, -8)
  EXPECT_DOUBLE_EQ(pass.x.back(), 45.0);   // the bin [44, 46)
  double passes = 0.0, fails = 0.0;
  for (std::size_t b = 0; b < pass.x.size(); ++b) {
    passes += pass.y[b];
    fails += fail.y[b];
    if (pass.x[b] == 1.0) EXPECT_EQ(pass.y[b], 2.0);  // 0.5 and 0.7 in [0, 2)
  }
  EXPECT_EQ(passes, 4.0);
  EXPECT_EQ(fails, 2.0);
  EXPECT_EQ(pass.title, "pass (4)");
  EXPECT_TRUE(yaw_error_histogram("yaw", "t", {}, {}, 2.0).series.empty());
}

}  // namespace
}  // namespace mato::report
