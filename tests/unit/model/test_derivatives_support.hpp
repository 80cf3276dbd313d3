#pragma once
// Central finite differences on the configuration manifold for the derivative tests: column i
// of d f / dq is (f(integrate(q, eps e_i)) - f(integrate(q, -eps e_i))) / (2 eps), using only
// integrate() and the function itself (never the derivative code under test).
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>

#include "mato/model/algorithms.hpp"

namespace mato::model::test {

inline constexpr double kFdStep = 1e-6;

inline MatX fd_dq(const Model& model, const VecX& q, const std::function<VecX(const VecX&)>& f,
                  double eps = kFdStep) {
  const VecX f0 = f(q);
  MatX out(f0.size(), model.nv);
  for (int i = 0; i < model.nv; ++i) {
    const VecX e = VecX::Unit(model.nv, i) * eps;
    out.col(i) = (f(integrate(model, q, e, 1.0)) - f(integrate(model, q, -e, 1.0))) / (2 * eps);
  }
  return out;
}

inline MatX fd_dx(const VecX& x, const std::function<VecX(const VecX&)>& f, double eps = kFdStep) {
  const VecX f0 = f(x);
  MatX out(f0.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    VecX plus = x, minus = x;
    plus[i] += eps;
    minus[i] -= eps;
    out.col(i) = (f(plus) - f(minus)) / (2 * eps);
  }
  return out;
}

// |analytic - fd| <= tol (1 + |fd|) entry by entry, naming the worst entry on failure.
inline ::testing::AssertionResult near_fd(const MatX& analytic, const MatX& fd, double tol) {
  if (analytic.rows() != fd.rows() || analytic.cols() != fd.cols()) {
    return ::testing::AssertionFailure() << "size " << analytic.rows() << "x" << analytic.cols()
                                         << " vs " << fd.rows() << "x" << fd.cols();
  }
  double worst = 0.0;
  Eigen::Index wr = 0, wc = 0;
  for (Eigen::Index c = 0; c < fd.cols(); ++c) {
    for (Eigen::Index r = 0; r < fd.rows(); ++r) {
      const double err = std::abs(analytic(r, c) - fd(r, c)) / (1.0 + std::abs(fd(r, c)));
      if (err > worst) {
        worst = err;
        wr = r;
        wc = c;
      }
    }
  }
  if (worst <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "worst relative error " << worst << " at (" << wr << ", " << wc << "): analytic "
         << analytic(wr, wc) << ", finite "
         << "difference " << fd(wr, wc) << " (tolerance " << tol << ")";
}

// A configuration near the standing pose of a quadruped (legs bent: contact Jacobians well
// conditioned), with a tilted base somewhere in space.
inline VecX bent_leg_configuration(const Model& model, const std::array<double, 12>& standing,
                                   std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VecX q = neutral(model);
  q.head<3>() << u(rng), u(rng), 0.3 + 0.1 * u(rng);
  const Quat r(Eigen::AngleAxisd(0.4 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
  q.segment<4>(3) << r.x(), r.y(), r.z(), r.w();
  for (int j = 0; j < 12; ++j) q[7 + j] = standing[static_cast<std::size_t>(j)] + 0.3 * u(rng);
  return q;
}

}  // namespace mato::model::test
