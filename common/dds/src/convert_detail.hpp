#pragma once
// Copies between Eigen vectors and the fixed arrays of the generated types, and the time
// conversions used by every convert_*.cpp.
#include <cstdint>

#include "mato/core/clock.hpp"
#include "mato/core/types.hpp"
#include "mato/motion/legs.hpp"

namespace mato::dds::detail {

// Exact for whole nanoseconds: the quotient of two exact doubles is correctly rounded, which
// multiplying by the inexact 1e-9 is not.
inline double seconds_of(std::int64_t ns) { return static_cast<double>(ns) / 1e9; }
inline std::int64_t ns_of(double seconds) { return to_nanoseconds(seconds); }

template <typename Derived, std::size_t N>
void copy_to(const Eigen::MatrixBase<Derived>& from, double (&to)[N]) {
  static_assert(Derived::SizeAtCompileTime == static_cast<int>(N));
  for (std::size_t i = 0; i < N; ++i) to[i] = from[static_cast<Eigen::Index>(i)];
}

template <std::size_t N, typename Derived>
void copy_from(const double (&from)[N], Eigen::MatrixBase<Derived>& to) {
  static_assert(Derived::SizeAtCompileTime == static_cast<int>(N));
  for (std::size_t i = 0; i < N; ++i) to[static_cast<Eigen::Index>(i)] = from[i];
}
template <std::size_t N, typename Derived>
void copy_from(const double (&from)[N], Eigen::MatrixBase<Derived>&& to) {
  copy_from(from, to);
}

inline Vec3 vec3_of(const double (&v)[3]) { return Vec3(v[0], v[1], v[2]); }

// Column j of a 3 x 4 per-leg matrix <-> element j of a Vec3[4].
inline void copy_to(const motion::LegVectors& from, double (&to)[kNumLegs][3]) {
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int i = 0; i < 3; ++i) to[leg][i] = from(i, leg);
}
inline motion::LegVectors legs_of(const double (&from)[kNumLegs][3]) {
  motion::LegVectors out;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int i = 0; i < 3; ++i) out(i, leg) = from[leg][i];
  return out;
}

inline void copy_to(const motion::ContactSet& from, bool (&to)[kNumLegs]) {
  for (int leg = 0; leg < kNumLegs; ++leg) to[leg] = from[static_cast<std::size_t>(leg)];
}
inline motion::ContactSet contacts_of(const bool (&from)[kNumLegs]) {
  motion::ContactSet out{};
  for (int leg = 0; leg < kNumLegs; ++leg) out[static_cast<std::size_t>(leg)] = from[leg];
  return out;
}

}  // namespace mato::dds::detail
