#include "mato/report/flight_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mato/core/error.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/centroidal.hpp"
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
  return std::atan2(2.0 * (o.w() * o.z() + o.x() * o.y()),
                    1.0 - 2.0 * (o.y() * o.y() + o.z() * o.z()));
}

Vec3 rpy_of(const Quat& o) {
  const double roll = std::atan2(2.0 * (o.w() * o.x() + o.y() * o.z()),
                                 1.0 - 2.0 * (o.x() * o.x() + o.y() * o.y()));
  const double pitch = std::asin(std::clamp(2.0 * (o.w() * o.y() - o.z() * o.x()), -1.0, 1.0));
  return Vec3(roll, pitch, yaw_of(o));
}

TrackingSeries tracking_series(const FlightLog& log, const motion::Trajectory& plan,
                               const model::Model& model, double plan_start) {
  ensure(!plan.empty(), "tracking: the plan has no knots");
  const auto first = std::lower_bound(log.samples.begin(), log.samples.end(), plan_start,
                                      [](const FlightSample& s, double t) { return s.time < t; });
  ensure(first != log.samples.end(),
         "tracking: the log ends at {:.3f} s, before the plan starts at {:.3f} s",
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

double up_axis_z(const Quat& o) { return o.normalized().toRotationMatrix()(2, 2); }

FlightMetrics flight_metrics(const TrackingSeries& series, const FlightLog& log,
                             const motion::Trajectory& plan, const FlightCriteria& criteria) {
  ensure(!series.plan_time.empty(), "flight metrics: empty tracking series");
  ensure(series.plan_time.size() <= log.samples.size(),
         "flight metrics: the series is longer than the log");
  FlightMetrics m;
  m.plan_duration = plan.end_time() - plan.start_time();
  m.zero_gravity =
      std::none_of(plan.knots.begin(), plan.knots.end(), [](const motion::TrajectoryKnot& k) {
        return std::any_of(k.contacts.begin(), k.contacts.end(), [](bool c) { return c; });
      });
  // The series holds the log from its first sample at or after the plan's start on.
  const std::size_t first = log.samples.size() - series.plan_time.size();
  const std::size_t n = series.plan_time.size();
  const FlightSample& last = log.samples.back();
  m.time_after_end = series.plan_time.back() - m.plan_duration;

  double planned_yaw = yaw_of(plan.knots.front().orientation());
  const double planned_start = planned_yaw;
  for (const auto& knot : plan.knots)
    planned_yaw = unwrap_near(yaw_of(knot.orientation()), planned_yaw);
  m.planned_yaw_change_deg = (planned_yaw - planned_start) * kDegrees;
  m.yaw_change_deg = (series.yaw.back() - series.yaw.front()) * kDegrees;
  m.yaw_error_deg = (series.yaw.back() - planned_yaw) * kDegrees;
  m.planned_final_height = plan.knots.back().q[2];
  m.xy_error = (last.q.head<2>() - plan.knots.back().q.head<2>()).norm();
  m.final_height = last.q[2];
  const Vec3 rpy = rpy_of(orientation_of(last.q));
  m.final_roll_deg = rpy[0] * kDegrees;
  m.final_pitch_deg = rpy[1] * kDegrees;

  m.min_height_after_end = std::numeric_limits<double>::infinity();
  double speed = 0.0, omega = 0.0;
  int resting = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const FlightSample& s = log.samples[first + i];
    const double t = series.plan_time[i];
    const double up = up_axis_z(orientation_of(s.q));
    if (up < m.min_up) {
      m.min_up = up;
      m.min_up_time = t;
    }
    m.body_contact = m.body_contact || s.body_contact;
    if (t >= m.plan_duration) {
      m.min_height_after_end = std::min(m.min_height_after_end, s.q[2]);
      m.max_yaw_error_after_end_deg =
          std::max(m.max_yaw_error_after_end_deg, std::abs(series.yaw[i] - planned_yaw) * kDegrees);
    }
    if (s.time >= last.time - criteria.rest_window - 1e-9) {
      speed += s.v.head<3>().norm();
      omega += s.v.segment<3>(3).norm();
      ++resting;
    }
    if (t <= m.plan_duration) {
      m.max_yaw_error_deg =
          std::max(m.max_yaw_error_deg, std::abs(series.yaw[i] - series.yaw_ref[i]) * kDegrees);
      m.max_com_error = std::max(m.max_com_error, (series.com[i] - series.com_ref[i]).norm());
      m.max_angular_momentum_error =
          std::max(m.max_angular_momentum_error,
                   (series.angular_momentum[i] - series.angular_momentum_ref[i]).norm());
    }
  }
  if (!std::isfinite(m.min_height_after_end)) m.min_height_after_end = m.final_height;
  m.end_speed = speed / resting;  // resting >= 1: the last sample is always in the window
  m.end_omega = omega / resting;
  m.upright = m.zero_gravity || m.min_up >= criteria.min_up;

  std::string& why = m.failure;
  auto fail = [&why](const std::string& what) { why += (why.empty() ? "" : "; ") + what; };
  if (m.time_after_end < criteria.min_time_after_end - 1e-6)
    fail(fmt::format("the log ends {:.2f} s after the plan (< {:.2f} s)", m.time_after_end,
                     criteria.min_time_after_end));
  if (!m.upright)
    fail(fmt::format("tipped: up-axis z {:.2f} at plan time {:.2f} s (< {:.2f})", m.min_up,
                     m.min_up_time, criteria.min_up));
  if (m.body_contact) fail("a link other than a foot touched the ground");
  if (!m.zero_gravity &&
      m.min_height_after_end < criteria.min_height_fraction * m.planned_final_height)
    fail(fmt::format("base down to {:.3f} m after the plan (< {:.2f} x {:.3f} m)",
                     m.min_height_after_end, criteria.min_height_fraction, m.planned_final_height));
  if (!(m.end_speed < criteria.max_end_speed))
    fail(fmt::format("not at rest: |v| {:.3f} m/s at the end", m.end_speed));
  if (!(m.end_omega < criteria.max_end_omega))
    fail(fmt::format("not at rest: |omega| {:.3f} rad/s at the end", m.end_omega));
  if (m.zero_gravity) {
    if (!(m.max_yaw_error_after_end_deg <= criteria.max_zero_g_yaw_error_deg))
      fail(fmt::format("yaw {:.1f} deg off the plan's final yaw after its end (> {:.1f})",
                       m.max_yaw_error_after_end_deg, criteria.max_zero_g_yaw_error_deg));
  } else if (!(std::abs(m.yaw_error_deg) <= criteria.max_yaw_error_deg)) {
    fail(fmt::format("final yaw {:.1f} deg off the plan's (> {:.1f})", m.yaw_error_deg,
                     criteria.max_yaw_error_deg));
  }
  if (!(m.xy_error <= criteria.max_xy_error))
    fail(fmt::format("final base xy {:.3f} m off the plan's (> {:.3f})", m.xy_error,
                     criteria.max_xy_error));
  m.verdict = why.empty();
  return m;
}

}  // namespace mato::report
