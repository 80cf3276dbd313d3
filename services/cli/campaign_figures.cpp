#include "campaign_figures.hpp"

#include <algorithm>
#include <cmath>

#include <spdlog/fmt/fmt.h>

#include "mato/core/error.hpp"
#include "mato/report/campaign_figures.hpp"

namespace mato::cli::campaign {

namespace {

constexpr int kBins = 4;         // per knob: 50 trials give about 12 per bin
constexpr double kYawBin = 2.0;  // deg

}  // namespace

std::vector<std::pair<report::Figure, std::string>> campaign_figures(
    const std::vector<TrialPoint>& points, const std::string& stem, const std::string& title) {
  struct Knob {
    const char* key;
    const char* label;
    double scale;
    double PerturbationSummary::*field;
  };
  const Knob knobs[] = {
      {"mass", "total mass (x nominal)", 1.0, &PerturbationSummary::total_mass_scale},
      {"friction", "friction coefficient", 1.0, &PerturbationSummary::friction},
      {"torque", "torque limit (x nominal)", 1.0, &PerturbationSummary::torque_limit_scale},
      {"ground", "ground height (mm)", 1e3, &PerturbationSummary::ground_height},
      {"push", "push impulse (N s)", 1.0, &PerturbationSummary::push_impulse},
      {"latency", "command latency (ms)", 1e3, &PerturbationSummary::latency},
  };
  std::vector<std::pair<report::Figure, std::string>> out;
  for (const Knob& k : knobs) {
    std::vector<report::TrialOutcome> outcomes;
    double lo = INFINITY, hi = -INFINITY;
    for (const TrialPoint& p : points) {
      const double v = k.scale * (p.perturbation.*k.field);
      outcomes.push_back({v, p.pass});
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    if (!(hi > lo)) continue;  // not drawn, or one value: no trend to show
    report::Figure f = report::pass_rate_figure(fmt::format("{}_pass_by_{}", stem, k.key),
                                                fmt::format("{}: pass rate by {}", title, k.label),
                                                k.label, outcomes, kBins);
    if (f.series.empty()) continue;
    out.emplace_back(std::move(f),
                     fmt::format("{}: the share of trials that pass, in {} equal bins of the "
                                 "drawn {} (every other knob drawn as well)",
                                 title, kBins, k.label));
  }
  std::vector<double> pass_errors, fail_errors;
  for (const TrialPoint& p : points) {
    if (!p.flown) continue;
    (p.pass ? pass_errors : fail_errors).push_back(p.yaw_error_deg);
  }
  // Fails that tipped over end anywhere: clip them to +-45 deg so the passes stay readable.
  for (double& e : fail_errors) e = std::clamp(e, -45.0, 45.0);
  report::Figure h = report::yaw_error_histogram(fmt::format("{}_yaw_error", stem),
                                                 fmt::format("{}: final yaw error", title),
                                                 pass_errors, fail_errors, kYawBin);
  if (!h.series.empty()) {
    out.emplace_back(std::move(h), fmt::format("{}: final yaw error against the plan's, in {:.0f} "
                                               "deg bins (failures beyond 45 deg drawn at 45)",
                                               title, kYawBin));
  }
  return out;
}

}  // namespace mato::cli::campaign
