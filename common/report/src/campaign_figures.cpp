#include "mato/report/campaign_figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "mato/core/error.hpp"

namespace mato::report {

std::vector<RateBin> pass_rate_bins(const std::vector<TrialOutcome>& outcomes, int bins) {
  ensure(bins >= 1, "pass rate: {} bins, need at least 1", bins);
  double lo = INFINITY, hi = -INFINITY;
  for (const TrialOutcome& o : outcomes) {
    if (!std::isfinite(o.value)) continue;
    lo = std::min(lo, o.value);
    hi = std::max(hi, o.value);
  }
  if (lo > hi) return {};
  const int n = hi > lo ? bins : 1;
  const double width = (hi - lo) / n;
  std::vector<RateBin> out(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    out[static_cast<std::size_t>(b)].from = lo + b * width;
    out[static_cast<std::size_t>(b)].to = b + 1 == n ? hi : lo + (b + 1) * width;
  }
  for (const TrialOutcome& o : outcomes) {
    if (!std::isfinite(o.value)) continue;
    const int b = width > 0.0 ? std::min(n - 1, static_cast<int>((o.value - lo) / width)) : 0;
    RateBin& bin = out[static_cast<std::size_t>(b)];
    ++bin.trials;
    bin.passes += o.pass ? 1 : 0;
  }
  return out;
}

Figure pass_rate_figure(const std::string& name, const std::string& title,
                        const std::string& xlabel, const std::vector<TrialOutcome>& outcomes,
                        int bins) {
  Figure f;
  f.name = name;
  f.title = title;
  f.xlabel = xlabel;
  f.ylabel = "trials that pass (%)";
  f.ymin = -5.0;
  f.ymax = 105.0;
  const std::vector<RateBin> rates = pass_rate_bins(outcomes, bins);
  Series s;
  int fewest = 0, most = 0;
  for (const RateBin& b : rates) {
    if (b.trials == 0) continue;
    s.x.push_back(0.5 * (b.from + b.to));
    s.y.push_back(100.0 * b.passes / b.trials);
    fewest = s.x.size() == 1 ? b.trials : std::min(fewest, b.trials);
    most = std::max(most, b.trials);
  }
  if (s.x.empty()) return f;
  s.title = fewest == most ? fmt::format("{} trials per bin", most)
                           : fmt::format("{}-{} trials per bin", fewest, most);
  s.style = "linespoints lw 2 pt 7";
  f.series.push_back(std::move(s));
  return f;
}

std::vector<HistogramBin> histogram(const std::vector<double>& values, double width, int max_bins) {
  ensure(std::isfinite(width) && width > 0.0, "histogram: bin width {} is not > 0", width);
  ensure(max_bins >= 1, "histogram: max_bins {} is not >= 1", max_bins);
  double min = INFINITY, max = -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    min = std::min(min, v);
    max = std::max(max, v);
  }
  if (min > max) return {};
  // Whole multiples of the width, so that the bins stay aligned on multiples of it.
  const auto bins_at = [&](double w) { return std::floor(max / w) - std::floor(min / w) + 1.0; };
  const double base = width;
  // The factor grows by at least 1 % a step, so that it terminates for any spread.
  for (double factor = std::ceil(bins_at(base) / max_bins);
       !(bins_at(width) <= max_bins) && std::isfinite(width);
       factor = std::max(factor + 1.0, std::ceil(1.01 * factor)))
    width = base * factor;
  ensure(std::isfinite(width) && bins_at(width) <= max_bins,
         "histogram: values from {} to {} do not fit in {} bins", min, max, max_bins);
  const double lo = std::floor(min / width), hi = std::floor(max / width);
  std::vector<HistogramBin> out(static_cast<std::size_t>(hi - lo) + 1);
  for (std::size_t b = 0; b < out.size(); ++b) {
    out[b].from = (lo + static_cast<double>(b)) * width;
    out[b].to = out[b].from + width;
  }
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ++out[static_cast<std::size_t>(std::floor(v / width) - lo)].count;
  }
  return out;
}

Figure yaw_error_histogram(const std::string& name, const std::string& title,
                           const std::vector<double>& pass_errors,
                           const std::vector<double>& fail_errors, double width) {
  Figure f;
  f.name = name;
  f.title = title;
  f.xlabel = "final yaw error against the plan's (deg)";
  f.ylabel = "trials";
  // Common bins: the histogram of both sets, then each set counted into it.
  std::vector<double> all = pass_errors;
  all.insert(all.end(), fail_errors.begin(), fail_errors.end());
  const std::vector<HistogramBin> bins = histogram(all, width);
  if (bins.empty()) return f;
  width = bins.front().to - bins.front().from;  // as histogram() chose it
  // Each error's bin as histogram() counts it, clamped: the width read back from the bins may
  // differ from the one they were cut with by a rounding error.
  const double first = std::round(bins.front().from / width);
  const auto bin_of = [&](double e) {
    const double b = std::floor(e / width) - first;
    return static_cast<std::size_t>(std::clamp(b, 0.0, static_cast<double>(bins.size() - 1)));
  };
  const auto series = [&](const std::vector<double>& errors, const std::string& label,
                          const char* colour) {
    Series s;
    s.title = fmt::format("{} ({})", label, errors.size());
    s.style = fmt::format("boxes fs transparent solid 0.5 lc rgb '{}'", colour);
    std::vector<int> counts(bins.size(), 0);
    for (double e : errors) {
      if (std::isfinite(e)) ++counts[bin_of(e)];
    }
    for (std::size_t b = 0; b < bins.size(); ++b) {
      s.x.push_back(0.5 * (bins[b].from + bins[b].to));
      s.y.push_back(counts[b]);
    }
    return s;
  };
  f.series.push_back(series(pass_errors, "pass", "#2e8b57"));
  f.series.push_back(series(fail_errors, "fail", "#c0392b"));
  return f;
}

}  // namespace mato::report
