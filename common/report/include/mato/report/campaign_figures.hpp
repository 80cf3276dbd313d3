#pragma once
// Figures of a Monte Carlo campaign (`mato campaign`, docs/cli.md): how often a plan flies as
// one perturbation knob grows, and how far the flights end from the plan's yaw. Pure data in,
// gnuplot figures out (figure.hpp).
#include <string>
#include <vector>

#include "mato/report/figure.hpp"

namespace mato::report {

// One trial as one knob saw it: the knob's drawn value and the flight's verdict.
struct TrialOutcome {
  double value = 0.0;
  bool pass = false;
};

// Trials whose drawn value lies in [from, to) (the last bin also holds `to`).
struct RateBin {
  double from = 0.0, to = 0.0;
  int trials = 0, passes = 0;
};

// Splits the finite values' range [min, max] into `bins` equal bins and counts the trials and
// passes in each; non-finite values (a knob the trial did not draw) are left out. A single
// distinct value gives one bin. Throws mato::Error for bins < 1.
std::vector<RateBin> pass_rate_bins(const std::vector<TrialOutcome>& outcomes, int bins);

// Pass rate (%) per bin against the bin's centre, as points joined by lines; the key names
// each bin's trial count range. An empty figure (no series) when no value is finite.
Figure pass_rate_figure(const std::string& name, const std::string& title,
                        const std::string& xlabel, const std::vector<TrialOutcome>& outcomes,
                        int bins);

struct HistogramBin {
  double from = 0.0, to = 0.0;
  int count = 0;
};

// Counts the finite values in bins of `width` aligned on multiples of width (a value on a
// boundary goes to the bin above it). Values spread over more than max_bins bins (a diverged
// flight's yaw error of 1e9 deg) widen the bins by a whole factor until at most max_bins cover
// them. Throws mato::Error for a width that is not > 0, max_bins < 1, or values no whole
// multiple of the width fits in max_bins bins (finite values beyond 1e307, or one bin for values
// either side of a multiple of every width).
inline constexpr int kMaxHistogramBins = 1000;
std::vector<HistogramBin> histogram(const std::vector<double>& values, double width,
                                    int max_bins = kMaxHistogramBins);

// Histogram of the final yaw error (deg) of the passes and of the failures, as boxes over
// common bins of `width` deg (wider when histogram() widens them). An empty figure when neither has
// a finite value.
Figure yaw_error_histogram(const std::string& name, const std::string& title,
                           const std::vector<double>& pass_errors,
                           const std::vector<double>& fail_errors, double width);

}  // namespace mato::report
