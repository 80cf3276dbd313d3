#include "mato/motion/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "mato/core/error.hpp"

namespace mato::motion {

double Trajectory::start_time() const {
  ensure(!knots.empty(), "trajectory '{}' has no knots", motion);
  return knots.front().time;
}

double Trajectory::end_time() const {
  ensure(!knots.empty(), "trajectory '{}' has no knots", motion);
  return knots.back().time;
}

namespace {

bool all_finite(const TrajectoryKnot& k) {
  return std::isfinite(k.time) && k.q.allFinite() && k.v.allFinite() && k.tau.allFinite() &&
         k.forces.allFinite() && k.h.allFinite() && k.com.allFinite() && k.feet.allFinite();
}

// Blend of two knots at fraction alpha in (0, 1) of the way from a to b.
TrajectoryKnot blend(const TrajectoryKnot& a, const TrajectoryKnot& b, double alpha, double t) {
  const auto lerp = [alpha](const auto& x, const auto& y) {
    return ((1.0 - alpha) * x + alpha * y).eval();
  };
  TrajectoryKnot out;
  out.time = t;
  out.q = lerp(a.q, b.q);
  // Eigen's slerp takes the shorter arc (it flips the sign of b when a.b < 0).
  const Quat orientation = a.orientation().slerp(alpha, b.orientation()).normalized();
  out.q.segment<4>(3) << orientation.x(), orientation.y(), orientation.z(), orientation.w();
  out.v = lerp(a.v, b.v);
  out.tau = lerp(a.tau, b.tau);
  out.forces = lerp(a.forces, b.forces);
  out.h = lerp(a.h, b.h);
  out.com = lerp(a.com, b.com);
  out.feet = lerp(a.feet, b.feet);
  out.contacts = a.contacts;  // held from the knot at or before t
  return out;
}

}  // namespace

void check_trajectory(const Trajectory& trajectory, double quaternion_tolerance) {
  const std::string name =
      trajectory.motion.empty() ? "trajectory" : "trajectory '" + trajectory.motion + "'";
  for (std::size_t i = 0; i < trajectory.knots.size(); ++i) {
    const TrajectoryKnot& k = trajectory.knots[i];
    ensure(all_finite(k), "{}: knot {} (t = {} s) holds a non-finite value", name, i, k.time);
    if (i > 0) {
      ensure(k.time > trajectory.knots[i - 1].time,
             "{}: knot {}: time {} s is not after the previous knot's {} s", name, i, k.time,
             trajectory.knots[i - 1].time);
    }
    const double norm = k.q.segment<4>(3).norm();
    ensure(std::abs(norm - 1.0) <= quaternion_tolerance,
           "{}: knot {} (t = {} s): base quaternion q[3..6] has norm {}, expected 1", name, i,
           k.time, norm);
  }
}

std::size_t segment_index(const Trajectory& trajectory, double t) {
  const auto& knots = trajectory.knots;
  ensure(!knots.empty(), "trajectory '{}' has no knots", trajectory.motion);
  if (knots.size() == 1) return 0;
  const auto after =
      std::upper_bound(knots.begin(), knots.end(), t,
                       [](double time, const TrajectoryKnot& k) { return time < k.time; });
  const auto index =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(after - knots.begin() - 1, 0));
  return std::min(index, knots.size() - 2);
}

TrajectoryKnot interpolate(const Trajectory& trajectory, double t) {
  const auto& knots = trajectory.knots;
  ensure(!knots.empty(), "trajectory '{}' has no knots: nothing to interpolate", trajectory.motion);
  ensure(!std::isnan(t), "interpolate: time is NaN");
  if (t <= knots.front().time) return knots.front();
  if (t >= knots.back().time) return knots.back();
  const std::size_t i = segment_index(trajectory, t);
  const TrajectoryKnot& a = knots[i];
  const TrajectoryKnot& b = knots[i + 1];
  if (t == a.time) return a;  // exact at the knots, untouched by renormalization
  const double alpha = (t - a.time) / (b.time - a.time);
  return blend(a, b, alpha, t);
}

}  // namespace mato::motion
