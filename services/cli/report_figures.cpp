#include "report_figures.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "mato/core/error.hpp"

namespace mato::cli {

void render_figure(const report::Figure& figure, const std::string& dir) {
  const std::string script = report::write_gnuplot(figure, dir);
  const std::string command = fmt::format("cd '{}' && gnuplot '{}' 2>&1", dir,
                                          std::filesystem::path(script).filename().string());
  const int status = std::system(command.c_str());
  ensure(status == 0, "gnuplot failed on {} (is gnuplot installed? `deploy/mato-dev deps`)",
         script);
}

std::vector<report::Figure::Band> flight_bands(const motion::Trajectory& plan,
                                               const std::string& label) {
  std::vector<report::Figure::Band> bands;
  bool open = false;
  for (const motion::TrajectoryKnot& k : plan.knots) {
    const bool flight =
        std::none_of(k.contacts.begin(), k.contacts.end(), [](bool c) { return c; });
    if (flight && !open) bands.push_back({k.time, k.time, label});
    if (flight) bands.back().to = k.time;
    open = flight;
  }
  return bands;
}

report::Figure canter_feet_figure(const std::string& name,
                                  const report::Labelled<motion::Trajectory>& plans,
                                  const std::vector<int>& legs, double ground_height,
                                  double foot_radius) {
  report::Figure f = report::foot_height_figure(name, plans, legs, ground_height + foot_radius);
  if (f.series.empty()) return f;
  f.ylabel = "foot-sphere centre z (m)";
  f.series.back().title = fmt::format("ground + {:.1f} mm foot radius", foot_radius * 1e3);
  for (const auto& [label, plan] : plans) {
    if (plan.empty()) continue;
    f.bands = flight_bands(plan, "flight");
    break;
  }
  return f;
}

report::Figure reorientation_yaw_figure(const std::string& name, const std::string& title,
                                        const report::Labelled<motion::Trajectory>& plans,
                                        double target_yaw_deg) {
  report::Figure f = report::yaw_figure(name, title, plans);
  if (f.series.empty()) return f;
  double t0 = f.series.front().x.front(), t1 = f.series.front().x.back();
  for (const report::Series& s : f.series) {
    t0 = std::min(t0, s.x.front());
    t1 = std::max(t1, s.x.back());
  }
  f.series.push_back({fmt::format("target {:.0f} deg", target_yaw_deg),
                      {t0, t1},
                      {target_yaw_deg, target_yaw_deg},
                      "lines dt 2 lc rgb 'gray30' lw 2"});
  return f;
}

report::Figure convergence_figure(const std::string& name, const std::string& title,
                                  const report::Labelled<const report::PlanRecord*>& plans,
                                  int term) {
  static const char* kTerms[] = {"CoM", "EE", "AM", "orientation", "inertia"};
  ensure(term >= 0 && term < 5, "convergence figure: residual term {} (0..4)", term);
  report::Figure f;
  f.name = name;
  f.title = title;
  f.xlabel = "alternating iteration";
  f.ylabel = fmt::format("{} residual / iteration 1's", kTerms[term]);
  const auto value = [term](const motion::ConsensusResiduals& r) {
    return term == 0   ? r.com
           : term == 1 ? r.ee
           : term == 2 ? r.am
           : term == 3 ? r.orientation
                       : r.inertia;
  };
  for (const auto& [label, plan] : plans) {
    if (!plan) continue;
    report::Series s{label, {}, {}, "linespoints lw 2 pt 7"};
    double first = 0.0;
    for (const report::IterationTimes& it : plan->iterations) {
      if (!it.wbd_ran) continue;
      if (s.x.empty()) first = value(it.residuals);
      if (!(first >= consensus::kNegligibleResidual)) break;  // NaN: an old record's inertia
      s.x.push_back(it.iteration);
      s.y.push_back(value(it.residuals) / first);
    }
    if (s.x.size() >= 2) f.series.push_back(std::move(s));
  }
  return f;
}

}  // namespace mato::cli
