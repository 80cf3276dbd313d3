#pragma once
// Private helpers for times that are meant to sit on a knot grid t_k = k * dt.
#include <cmath>

namespace mato::motion::detail {

// Two instants closer than this are the same instant (well below any time step in use).
inline constexpr double kTimeTolerance = 1e-9;

// Nearest knot index of time t.
inline long nearest_knot(double t, double dt) { return std::lround(t / dt); }

// True when t is k * dt for an integer k, up to rounding of the decimal inputs.
inline bool on_grid(double t, double dt) {
  const double steps = t / dt;
  return std::abs(steps - std::round(steps)) <= 1e-6;
}

}  // namespace mato::motion::detail
