#include "validate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mato::qp::detail {
namespace {

using Kind = InputIssue::Kind;

InputIssue issue(Kind kind, const char* field, int row = -1, int col = -1) {
  return InputIssue{kind, field, row, col};
}

InputIssue check_settings(const Settings& s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (s.max_iterations < 0) return issue(Kind::BadSetting, "settings.max_iterations");
  if (!positive(s.feasibility_tolerance))
    return issue(Kind::BadSetting, "settings.feasibility_tolerance");
  if (!positive(s.dependency_tolerance) || s.dependency_tolerance >= 1.0)
    return issue(Kind::BadSetting, "settings.dependency_tolerance");
  if (!(std::isfinite(s.symmetry_tolerance) && s.symmetry_tolerance >= 0.0))
    return issue(Kind::BadSetting, "settings.symmetry_tolerance");
  if (!positive(s.pivot_tolerance)) return issue(Kind::BadSetting, "settings.pivot_tolerance");
  if (!positive(s.regularization)) return issue(Kind::BadSetting, "settings.regularization");
  if (s.max_proximal_iterations < 1)
    return issue(Kind::BadSetting, "settings.max_proximal_iterations");
  if (!positive(s.proximal_tolerance))
    return issue(Kind::BadSetting, "settings.proximal_tolerance");
  if (!positive(s.unboundedness_tolerance))
    return issue(Kind::BadSetting, "settings.unboundedness_tolerance");
  return {};
}

InputIssue check_sizes(const Problem& p, int n, int m) {
  if (p.P.rows() != n || p.P.cols() != n) return issue(Kind::Size, "P");
  if (p.q.size() != n) return issue(Kind::Size, "q");
  if (p.C.rows() != m || (p.C.cols() != n && m > 0)) return issue(Kind::Size, "C");
  if (p.l.size() != m) return issue(Kind::Size, "l");
  if (p.u.size() != m) return issue(Kind::Size, "u");
  if (p.x_min.size() != n) return issue(Kind::Size, "x_min");
  if (p.x_max.size() != n) return issue(Kind::Size, "x_max");
  return {};
}

// Column-major scan so the reported element is the first in memory order.
// Fast path: a product with zero is NaN exactly for NaN and infinite entries, and a vectorized
// sum carries any NaN through.
template <typename Dense> bool all_finite(const Dense& a) {
  return !std::isnan((a.array() * 0.0).sum());
}

InputIssue check_finite(const MatX& a, const char* field) {
  if (all_finite(a)) return {};
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      if (!std::isfinite(a(i, j))) return issue(Kind::NotFinite, field, int(i), int(j));
  return {};
}

InputIssue check_finite(const VecX& v, const char* field) {
  if (all_finite(v)) return {};
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return issue(Kind::NotFinite, field, int(i));
  return {};
}

// lower may be -inf and upper +inf; neither may be NaN, lower <= upper, and the interval must
// contain a real number (lower < +inf, upper > -inf).
InputIssue check_interval(const VecX& lower, const VecX& upper, const char* lower_name,
                          const char* upper_name) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (std::isnan(lower[i])) return issue(Kind::NotFinite, lower_name, int(i));
    if (std::isnan(upper[i])) return issue(Kind::NotFinite, upper_name, int(i));
    if (lower[i] == kInf) return issue(Kind::EmptyInterval, lower_name, int(i));
    if (upper[i] == -kInf) return issue(Kind::EmptyInterval, upper_name, int(i));
    if (lower[i] > upper[i]) return issue(Kind::EmptyInterval, lower_name, int(i));
  }
  return {};
}

// One pass over P for finiteness and symmetry. The scale is max diag(P), which bounds every
// |P(i, j)| when P is positive semidefinite (and a P that is not gets rejected later anyway).
InputIssue check_hessian(const MatX& P, double tolerance) {
  const Eigen::Index n = P.rows();
  double scale = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!std::isfinite(P(j, j))) return issue(Kind::NotFinite, "P", int(j), int(j));
    scale = std::max(scale, std::abs(P(j, j)));
  }
  const double allowed = tolerance * scale;
  // Tile by tile, so that reading the upper triangle row-wise stays in cache.
  constexpr Eigen::Index kTile = 16;
  for (Eigen::Index j0 = 0; j0 < n; j0 += kTile) {
    for (Eigen::Index i0 = j0; i0 < n; i0 += kTile) {
      for (Eigen::Index j = j0; j < std::min(j0 + kTile, n); ++j) {
        for (Eigen::Index i = std::max(i0, j + 1); i < std::min(i0 + kTile, n); ++i) {
          const double lower = P(i, j), upper = P(j, i);
          if (std::abs(lower - upper) <= allowed) continue;  // false for NaN and infinities too
          if (!std::isfinite(lower)) return issue(Kind::NotFinite, "P", int(i), int(j));
          if (!std::isfinite(upper)) return issue(Kind::NotFinite, "P", int(j), int(i));
          return issue(Kind::NotSymmetric, "P", int(i), int(j));
        }
      }
    }
  }
  return {};
}

}  // namespace

InputIssue validate(const Problem& problem, const Settings& settings, int n, int m) {
  InputIssue found;
  const auto failed = [&found](InputIssue candidate) {
    found = candidate;
    return found.kind != Kind::None;
  };
  if (failed(check_settings(settings)) || failed(check_sizes(problem, n, m)) ||
      failed(check_hessian(problem.P, settings.symmetry_tolerance)) ||
      failed(check_finite(problem.q, "q")) || failed(check_finite(problem.C, "C")) ||
      failed(check_interval(problem.l, problem.u, "l", "u")) ||
      failed(check_interval(problem.x_min, problem.x_max, "x_min", "x_max")))
    return found;
  return {};
}

}  // namespace mato::qp::detail
