#include "mato/centroidal/initial_guess.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>

#include "mato/centroidal/ellipsoid.hpp"
#include "mato/centroidal/rotation.hpp"

namespace mato::centroidal {
namespace {

// Piecewise-linear interpolation over knots through sparse keys, held constant outside them.
std::vector<Vec3> interpolate_keys(const std::map<int, Vec3>& keys, int knots,
                                   const Vec3& fallback) {
  std::vector<Vec3> out(static_cast<std::size_t>(knots), fallback);
  if (keys.empty()) return out;
  for (int k = 0; k < knots; ++k) {
    const auto after = keys.lower_bound(k);
    if (after == keys.end()) {
      out[static_cast<std::size_t>(k)] = std::prev(after)->second;
    } else if (after->first == k || after == keys.begin()) {
      out[static_cast<std::size_t>(k)] = after->second;
    } else {
      const auto before = std::prev(after);
      const double s = double(k - before->first) / double(after->first - before->first);
      out[static_cast<std::size_t>(k)] = (1.0 - s) * before->second + s * after->second;
    }
  }
  return out;
}

// Central differences (one-sided at the ends).
std::vector<Vec3> differentiate(const std::vector<Vec3>& x, double dt) {
  const std::size_t n = x.size();
  std::vector<Vec3> out(n, Vec3::Zero());
  if (n < 2) return out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = k + 1 == n ? n - 1 : k + 1;
    out[k] = (x[b] - x[a]) / (double(b - a) * dt);
  }
  return out;
}

bool any_contact(const CentroidalProblem& problem, int k) {
  return motion::count(problem.contacts[static_cast<std::size_t>(k)]) > 0;
}

// The supported terrain point nearest to (x, y) of `p` within the kinematic box (searched on a
// 1 cm grid), at the terrain height; `p` itself where nothing nearby supports a foot.
Vec3 supported_foothold(const motion::Terrain& terrain, const Vec3& p, const Vec3& half_extent) {
  const motion::TerrainPoint here = terrain.at(p.x(), p.y());
  if (here.supported) return Vec3(p.x(), p.y(), here.height);
  constexpr double kStep = 0.01;
  const int nx = static_cast<int>(half_extent.x() / kStep),
            ny = static_cast<int>(half_extent.y() / kStep);
  std::optional<Vec3> best;
  for (int i = -nx; i <= nx; ++i)
    for (int k = -ny; k <= ny; ++k) {
      const double x = p.x() + i * kStep, y = p.y() + k * kStep;
      const motion::TerrainPoint point = terrain.at(x, y);
      if (!point.supported) continue;
      const Vec3 candidate(x, y, point.height);
      if (!best || (candidate - p).head<2>().norm() < (*best - p).head<2>().norm())
        best = candidate;
    }
  return best.value_or(p);
}

// Re-draws each flight phase as the ballistic arc between the stance knots around it: linear
// interpolation plus the gravity sag 1/2 g (t - ta)(t - tb).
void add_ballistic_arcs(const CentroidalProblem& problem, std::vector<Vec3>& com) {
  const int N = problem.knots;
  int k = 0;
  while (k < N) {
    if (any_contact(problem, k)) {
      ++k;
      continue;
    }
    const int first = k;
    while (k < N && !any_contact(problem, k)) ++k;
    const int last = k - 1;
    if (first == 0 || k == N) continue;  // no stance on one side: nothing to arc between
    const double ta = problem.time(first - 1), tb = problem.time(last + 1);
    const Vec3 a = com[static_cast<std::size_t>(first - 1)],
               b = com[static_cast<std::size_t>(last + 1)];
    for (int i = first; i <= last; ++i) {
      const double t = problem.time(i);
      const double s = (t - ta) / (tb - ta);
      com[static_cast<std::size_t>(i)] =
          (1.0 - s) * a + s * b + 0.5 * problem.spec.gravity * (t - ta) * (t - tb);
    }
  }
}

// Moves the CoM of each stance knot into the region where every stance foot is inside its
// kinematic box (axis-aligned approximation in the trunk's yaw frame; the midpoint of the
// per-foot bounds where they do not intersect).
void keep_over_support(const CentroidalProblem& problem, const std::vector<Vec3>& rpy,
                       const std::array<std::vector<Vec3>, kNumLegs>& feet, const Vec3& half_extent,
                       std::vector<Vec3>& com) {
  for (int k = 0; k < problem.knots; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const Mat3 R = rotation_from_rpy(rpy[i]);
    Vec3 lower = Vec3::Constant(-std::numeric_limits<double>::infinity());
    Vec3 upper = -lower;
    bool any = false;
    for (int j = 0; j < kNumLegs; ++j) {
      if (!problem.in_contact(k, j)) continue;
      any = true;
      // Foot in the trunk frame: R^T (p - r) in [c - b, c + b]  =>  R^T r in R^T p - c -+ b.
      const Vec3 centre =
          R.transpose() * feet[static_cast<std::size_t>(j)][i] - problem.robot.nominal_feet.col(j);
      lower = lower.cwiseMax(centre - half_extent);
      upper = upper.cwiseMin(centre + half_extent);
    }
    if (!any) continue;
    Vec3 local = R.transpose() * com[i];
    for (int c = 0; c < 3; ++c)
      local[c] = lower[c] <= upper[c] ? std::clamp(local[c], lower[c], upper[c])
                                      : 0.5 * (lower[c] + upper[c]);
    com[i] = R * local;
  }
}

// Central differences, with the velocities the spec fixes at its target knots.
std::vector<Vec3> differentiate_with_targets(const std::vector<Vec3>& x, double dt,
                                             const CentroidalProblem& problem, bool linear) {
  std::vector<Vec3> rate = differentiate(x, dt);
  for (const KnotTarget& t : problem.targets) {
    const auto i = static_cast<std::size_t>(t.knot);
    if (linear && t.pose.linear_velocity) rate[i] = *t.pose.linear_velocity;
    if (!linear && t.pose.angular_velocity)
      rate[i] = rpy_rates_from_angular_velocity(x[i], *t.pose.angular_velocity);
  }
  return rate;
}

}  // namespace

CentroidalTrajectory guess_from_spec(const CentroidalProblem& problem, bool ellipsoid,
                                     const Vec3& half_extent) {
  const int N = problem.knots;
  const double dt = problem.time_step;
  const double mass = problem.robot.mass;
  const auto idx = [](int k) { return static_cast<std::size_t>(k); };

  // Orientation and CoM keys from the targets.
  std::map<int, Vec3> rpy_keys;
  for (const KnotTarget& t : problem.targets)
    if (t.pose.rpy) rpy_keys[t.knot] = *t.pose.rpy;
  const Vec3 rpy0 = *problem.spec.initial.rpy;
  const std::vector<Vec3> rpy = interpolate_keys(rpy_keys, N, rpy0);
  std::map<int, Vec3> com_keys;
  for (const KnotTarget& t : problem.targets)
    if (t.pose.position)
      com_keys[t.knot] = *t.pose.position + rotation_from_rpy(rpy[idx(t.knot)]) * t.com_offset;
  std::vector<Vec3> com = interpolate_keys(com_keys, N, problem.initial_com);

  bool has_contact = false;
  for (int k = 0; k < N; ++k) has_contact = has_contact || any_contact(problem, k);
  const std::vector<Vec3> theta = ellipsoid && !has_contact ? std::vector<Vec3>(idx(N), rpy0) : rpy;

  // Feet: keys from the stance phases and the spec's footholds, interpolated in between; before
  // the first and after the last key a foot moves with the trunk.
  const auto nominal = [&](int k, int j) -> Vec3 {
    return com[idx(k)] + rotation_from_rpy(rpy[idx(k)]) * problem.robot.nominal_feet.col(j);
  };
  std::array<std::vector<Vec3>, kNumLegs> feet;
  for (int j = 0; j < kNumLegs; ++j) {
    std::map<int, Vec3> keys;
    for (const KnotTarget& t : problem.targets)
      if (t.pose.feet) keys[t.knot] = t.pose.feet->col(j);
    int k = 0;
    while (k < N) {
      if (!problem.in_contact(k, j)) {
        ++k;
        continue;
      }
      const int first = k;
      while (k < N && problem.in_contact(k, j)) ++k;
      const int last = k - 1;
      std::optional<Vec3> foothold;
      for (int i = first; i <= last && !foothold; ++i)
        if (keys.count(i)) foothold = keys[i];
      if (!foothold)
        foothold =
            supported_foothold(problem.spec.terrain, nominal((first + last) / 2, j), half_extent);
      for (int i = first; i <= last; ++i) keys[i] = *foothold;
    }
    feet[idx(j)].resize(idx(N));
    for (int i = 0; i < N; ++i) {
      const auto after = keys.lower_bound(i);
      Vec3 p;
      if (keys.empty()) {
        p = nominal(i, j);
      } else if (after != keys.end() && after->first == i) {
        p = after->second;
      } else if (after == keys.end()) {
        const auto before = std::prev(after);
        p = before->second + nominal(i, j) - nominal(before->first, j);
      } else if (after == keys.begin()) {
        p = after->second + nominal(i, j) - nominal(after->first, j);
      } else {
        const auto before = std::prev(after);
        const double s = double(i - before->first) / double(after->first - before->first);
        p = (1.0 - s) * before->second + s * after->second;
      }
      feet[idx(j)][idx(i)] = p;
    }
  }

  // The CoM over its support in stance, ballistic in flight; then the velocities.
  keep_over_support(problem, rpy, feet, half_extent, com);
  add_ballistic_arcs(problem, com);
  const std::vector<Vec3> com_velocity = differentiate_with_targets(com, dt, problem, true);
  const std::vector<Vec3> theta_rate = differentiate_with_targets(theta, dt, problem, false);

  CentroidalTrajectory out;
  out.robot = problem.robot.name;
  out.motion = problem.spec.name;
  out.mass = mass;
  out.ellipsoid = ellipsoid;
  out.knots.resize(idx(N));
  Vec3 gamma_previous = problem.initial_ellipsoid.rpy;
  std::vector<Vec3> momentum(idx(N));
  for (int k = 0; k < N; ++k) {
    CentroidalKnot& knot = out.knots[idx(k)];
    knot.time = problem.time(k);
    knot.contacts = problem.contacts[idx(k)];
    knot.com = com[idx(k)];
    knot.com_velocity = com_velocity[idx(k)];
    knot.theta = theta[idx(k)];
    knot.theta_rate = theta_rate[idx(k)];
    const int stance = motion::count(knot.contacts);
    for (int j = 0; j < kNumLegs; ++j) {
      knot.feet.col(j) = feet[idx(j)][idx(k)];
      knot.forces.col(j) =
          problem.in_contact(k, j) ? Vec3(-mass * problem.spec.gravity / stance) : Vec3::Zero();
    }
    knot.semi_axes = problem.initial_ellipsoid.semi_axes;
    knot.ellipsoid_rpy = rpy_from_rotation(
        rotation_from_rpy(rpy[idx(k)]) * problem.ellipsoid_offset, gamma_previous);
    gamma_previous = knot.ellipsoid_rpy;
    if (ellipsoid) {
      knot.inertia = ellipsoid_inertia(knot.semi_axes, knot.ellipsoid_rpy, mass);
    } else {
      const Mat3 R = rotation_from_rpy(knot.theta);
      knot.inertia = R * problem.robot.standing_inertia * R.transpose();
    }
    knot.angular_momentum = knot.inertia * knot.angular_velocity();
    momentum[idx(k)] = knot.angular_momentum;
  }
  const std::vector<Vec3> momentum_rate = differentiate(momentum, dt);
  for (int k = 0; k < N; ++k) out.knots[idx(k)].angular_momentum_rate = momentum_rate[idx(k)];
  return out;
}

CentroidalTrajectory guess_from_reference(const CentroidalProblem& problem,
                                          const WholeBodyReference& reference, bool ellipsoid,
                                          const Vec3& half_extent) {
  check_reference(reference, problem);
  CentroidalTrajectory out = guess_from_spec(problem, ellipsoid, half_extent);
  const double mass = problem.robot.mass;
  const auto N = out.knots.size();
  std::vector<Vec3> momentum(N), velocity(N);
  Vec3 gamma_previous = problem.initial_ellipsoid.rpy;
  for (std::size_t k = 0; k < N; ++k) {
    const ReferenceKnot& ref = reference.knots[k];
    CentroidalKnot& knot = out.knots[k];
    knot.com = ref.com;
    knot.com_velocity = ref.linear_momentum / mass;
    knot.angular_momentum = ref.angular_momentum;
    knot.feet = ref.feet;
    if (ellipsoid) {
      const EllipsoidFit fit =
          fit_ellipsoid(ref.inertia, mass, rotation_from_rpy(gamma_previous), gamma_previous);
      knot.semi_axes = fit.semi_axes;
      knot.ellipsoid_rpy = fit.rpy;
      gamma_previous = fit.rpy;
    }
    knot.inertia =
        ellipsoid ? ellipsoid_inertia(knot.semi_axes, knot.ellipsoid_rpy, mass) : ref.inertia;
    momentum[k] = ref.angular_momentum;
    velocity[k] = knot.com_velocity;
  }
  const std::vector<Vec3> momentum_rate = differentiate(momentum, problem.time_step);
  const std::vector<Vec3> acceleration = differentiate(velocity, problem.time_step);
  for (std::size_t k = 0; k < N; ++k) {
    CentroidalKnot& knot = out.knots[k];
    knot.angular_momentum_rate = momentum_rate[k];
    const int stance = motion::count(knot.contacts);
    const Vec3 total = mass * (acceleration[k] - problem.spec.gravity);
    for (int j = 0; j < kNumLegs; ++j)
      knot.forces.col(j) =
          knot.contacts[static_cast<std::size_t>(j)] ? Vec3(total / stance) : Vec3::Zero();
  }
  return out;
}

}  // namespace mato::centroidal
