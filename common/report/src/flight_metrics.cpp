#include "mato/report/flight_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mato/core/error.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/data.hpp"

namespace mato::report {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// The representative of `angle` (mod 2 pi) nearest to `previous`: unwrapping sample by sample.
double unwrap_near(double angle, double previous) {
  return angle + 2.0 * std::numbers::pi * std::round((previous - angle) / (2.0 * std::numbers::pi));
}

Quat orientation_of(const motion::ConfigVector& q) { return Quat(q[6], q[3], q[4], q[5]); }

}  // namespace

double yaw_of(const Quat& o) {
  return std::atan2(2.0 * (o.w() * o.z() + o.x() * o.y()), 1.0 - 2.0 * (o.y() * o.y() + o.z() * o.z()));
}

Vec3 rpy_of(const Quat& o) {
  const double roll = std::atan2(2.0 * (o.w() * o.x() + o.y() * o.z()), 1.0 - 2.0 * (o.x() * o.x() + o.y() * o.y()));
  const double pitch = std::asin(std::clamp(2.0 * (o.w() * o.y() - o.z() * o.x()), -1.0, 1.0));
  return Vec3(roll, pitch, yaw_of(o));
}

TrackingSeries tracking_series(const FlightLog& log, const motion::Trajectory& plan, const model::Model& model,
                               double plan_start) {
  ensure(!plan.empty(), "tracking: the plan has no knots");
  const auto first = std::lower_bound(log.samples.begin(), log.samples.end(), plan_start,
                                      [](const FlightSample& s, double t) { return s.time < t; });
  ensure(first != log.samples.end(), "tracking: the log ends at {:.3f} s, before the plan starts at {:.3f} s",
         log.samples.back().time, plan_start);
  model::Data data(model);
  TrackingSeries out;
  // Unwrap the plan's yaw from its first knot, and the executed yaw from the reference it
  // starts next to (both count turns the same way).
  double yaw_ref = yaw_of(plan.knots.front().orientation());
  double yaw = yaw_ref;
  for (auto it = first; it != log.samples.end(); ++it) {
    const double t = it->time - plan_start;
    const motion::TrajectoryKnot ref = motion::interpolate(plan, plan.start_time() + t);
    yaw_ref = unwrap_near(yaw_of(ref.orientation()), yaw_ref);
    yaw = unwrap_near(yaw_of(orientation_of(it->q)), it == first ? yaw_ref : yaw);
    const VecX q = it->q, v = it->v;
    const Vec6 h = model::centroidal_momentum(model, data, q, v);
    out.plan_time.push_back(t);
    out.yaw.push_back(yaw);
    out.yaw_ref.push_back(yaw_ref);
    out.angular_momentum.push_back(h.tail<3>());
    out.angular_momentum_ref.push_back(ref.angular_momentum());
    out.com.push_back(data.com);
    out.com_ref.push_back(ref.com);
  }
  return out;
}

FlightMetrics flight_metrics(const TrackingSeries& series, const FlightLog& log, const motion::Trajectory& plan,
                             double plan_start, const UprightCriteria& criteria) {
  ensure(!series.plan_time.empty(), "flight metrics: empty tracking series");
  FlightMetrics m;
  const double duration = plan.end_time() - plan.start_time();
  // The last sample at or before the judging time.
  std::size_t judged = 0;
  while (judged + 1 < series.plan_time.size() && series.plan_time[judged + 1] <= duration + criteria.settle_time) ++judged;
  m.judged_at = series.plan_time[judged];
  m.yaw_change_deg = (series.yaw[judged] - series.yaw.front()) * kDegrees;
  double planned_yaw = yaw_of(plan.knots.front().orientation());
  const double planned_start = planned_yaw;
  for (const auto& knot : plan.knots) planned_yaw = unwrap_near(yaw_of(knot.orientation()), planned_yaw);
  m.planned_yaw_change_deg = (planned_yaw - planned_start) * kDegrees;

  const double judged_time = plan_start + m.judged_at;
  const auto at = std::lower_bound(log.samples.begin(), log.samples.end(), judged_time - 1e-9,
                                   [](const FlightSample& s, double t) { return s.time < t; });
  const FlightSample& last = at == log.samples.end() ? log.samples.back() : *at;
  const Vec3 rpy = rpy_of(orientation_of(last.q));
  m.final_roll_deg = rpy[0] * kDegrees;
  m.final_pitch_deg = rpy[1] * kDegrees;
  m.final_height = last.q[2];
  m.planned_final_height = plan.knots.back().q[2];
  for (const FlightSample& s : log.samples) m.body_contact |= s.time >= plan_start && s.time <= judged_time && s.body_contact;
  m.upright = !m.body_contact && std::abs(m.final_roll_deg) <= criteria.max_tilt_deg &&
              std::abs(m.final_pitch_deg) <= criteria.max_tilt_deg &&
              m.final_height >= m.planned_final_height - criteria.max_sag;

  for (std::size_t i = 0; i < series.plan_time.size(); ++i) {
    if (series.plan_time[i] > duration) break;
    m.max_yaw_error_deg = std::max(m.max_yaw_error_deg, std::abs(series.yaw[i] - series.yaw_ref[i]) * kDegrees);
    m.max_com_error = std::max(m.max_com_error, (series.com[i] - series.com_ref[i]).norm());
    m.max_angular_momentum_error =
        std::max(m.max_angular_momentum_error, (series.angular_momentum[i] - series.angular_momentum_ref[i]).norm());
  }
  return m;
}

}  // namespace mato::report
