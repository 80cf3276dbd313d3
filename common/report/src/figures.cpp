#include "mato/report/figures.hpp"

#include <cmath>
#include <numbers>

#include "mato/core/error.hpp"
#include "mato/motion/legs.hpp"

namespace mato::report {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

std::vector<double> times_of(const motion::Trajectory& t) {
  std::vector<double> x;
  for (const auto& k : t.knots) x.push_back(k.time);
  return x;
}

std::vector<double> unwrapped_yaw_deg(const motion::Trajectory& t) {
  std::vector<double> y;
  double previous = 0.0;
  for (std::size_t i = 0; i < t.knots.size(); ++i) {
    double yaw = yaw_of(t.knots[i].orientation());
    if (i > 0)
      yaw += 2.0 * std::numbers::pi * std::round((previous - yaw) / (2.0 * std::numbers::pi));
    previous = yaw;
    y.push_back(yaw * kDegrees);
  }
  return y;
}

Figure base(const std::string& name, const std::string& title, const std::string& xlabel,
            const std::string& ylabel) {
  Figure f;
  f.name = name;
  f.title = title;
  f.xlabel = xlabel;
  f.ylabel = ylabel;
  return f;
}

// Reference dashed, executed solid, in matching order.
const char* kDashed = "lines dt 2 lw 2";

}  // namespace

Figure foot_height_figure(const std::string& name, const Labelled<motion::Trajectory>& plans,
                          const std::vector<int>& legs, double ground_height) {
  Figure f = base(name, "Foot height", "time (s)", "foot z (m)");
  double t_min = 0.0, t_max = 0.0;
  for (const auto& [label, plan] : plans) {
    if (plan.empty()) continue;
    t_min = std::min(t_min, plan.start_time());
    t_max = std::max(t_max, plan.end_time());
    for (int leg : legs) {
      Series s{label + " " + std::string(motion::leg_name(leg)), times_of(plan), {}};
      for (const auto& k : plan.knots) s.y.push_back(k.feet(2, leg));
      f.series.push_back(std::move(s));
    }
  }
  if (!f.series.empty()) {
    f.series.push_back(
        {"ground", {t_min, t_max}, {ground_height, ground_height}, "lines lc rgb 'gray40' lw 3"});
  }
  return f;
}

Figure yaw_figure(const std::string& name, const std::string& title,
                  const Labelled<motion::Trajectory>& plans) {
  Figure f = base(name, title, "time (s)", "yaw (deg)");
  for (const auto& [label, plan] : plans) {
    if (!plan.empty()) f.series.push_back({label, times_of(plan), unwrapped_yaw_deg(plan)});
  }
  return f;
}

Figure semi_axes_figure(const std::string& name, const Labelled<const PlanRecord*>& records) {
  Figure f = base(name, "Equimomental ellipsoid semi-axes", "time (s)", "semi-axis (m)");
  const char* axes[] = {"a", "b", "c"};
  std::size_t record_index = 0;
  for (const auto& [label, record] : records) {
    if (record == nullptr || record->semi_axes.empty()) continue;
    ensure(record->centroidal_trajectory.has_value() &&
               record->centroidal_trajectory->size() == record->semi_axes.size(),
           "semi-axes figure: plan '{}' has {} semi-axes but no CEN trajectory of that many knots",
           label, record->semi_axes.size());
    const auto x = times_of(*record->centroidal_trajectory);
    for (int a = 0; a < 3; ++a) {
      Series s{label + " " + axes[a], x, {}, record_index == 0 ? "lines lw 2" : kDashed};
      for (const Vec3& e : record->semi_axes) s.y.push_back(e[a]);
      f.series.push_back(std::move(s));
    }
    ++record_index;
  }
  return f;
}

Figure angular_momentum_z_figure(const std::string& name, const std::string& title,
                                 const Labelled<motion::Trajectory>& plans) {
  Figure f = base(name, title, "time (s)", "angular momentum z (kg m^2/s)");
  for (const auto& [label, plan] : plans) {
    if (plan.empty()) continue;
    Series s{label, times_of(plan), {}};
    for (const auto& k : plan.knots) s.y.push_back(k.h[5]);
    f.series.push_back(std::move(s));
  }
  return f;
}

Figure tracking_yaw_figure(const std::string& name, const Labelled<TrackingSeries>& flights) {
  Figure f = base(name, "Yaw tracking in simulation", "plan time (s)", "yaw (deg)");
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const auto& [label, series] = flights[i];
    if (i == 0) {
      Series ref{"reference", series.plan_time, {}, kDashed};
      for (double y : series.yaw_ref) ref.y.push_back(y * kDegrees);
      f.series.push_back(std::move(ref));
    }
    Series s{label, series.plan_time, {}};
    for (double y : series.yaw) s.y.push_back(y * kDegrees);
    f.series.push_back(std::move(s));
  }
  return f;
}

Figure tracking_momentum_figure(const std::string& name, const Labelled<TrackingSeries>& flights) {
  Figure f = base(name, "Angular momentum tracking in simulation", "plan time (s)",
                  "angular momentum z (kg m^2/s)");
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const auto& [label, series] = flights[i];
    if (i == 0) {
      Series ref{"reference", series.plan_time, {}, kDashed};
      for (const Vec3& l : series.angular_momentum_ref) ref.y.push_back(l.z());
      f.series.push_back(std::move(ref));
    }
    Series s{label, series.plan_time, {}};
    for (const Vec3& l : series.angular_momentum) s.y.push_back(l.z());
    f.series.push_back(std::move(s));
  }
  return f;
}

}  // namespace mato::report
