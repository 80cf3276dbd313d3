#pragma once
// Small action models written for the solver tests: a linear-quadratic node (for the Riccati
// check), a unicycle and a pendulum (nonlinear), and a model that misbehaves on purpose.
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>

#include "mato/ocp/action_model.hpp"
#include "mato/ocp/shooting_problem.hpp"

namespace mato::ocp::test {

// x' = A x + B u + c;  l = dt (x'Qx/2 + u'Ru/2 + x'N u + q'x + r'u).
class LinearQuadraticModel final : public ActionModel {
 public:
  MatX A, B, Q, R, N;
  VecX c, q, r;

  LinearQuadraticModel(int nx, int nu, unsigned seed, bool terminal = false)
      : ActionModel(std::make_shared<VectorState>(nx), terminal ? 0 : nu) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    auto random = [&](int rows, int cols) {
      MatX m(rows, cols);
      for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) m(i, j) = n01(rng);
      return m;
    };
    const int m = this->nu();
    A = MatX::Identity(nx, nx) + 0.1 * random(nx, nx);
    B = random(nx, m);
    c = 0.1 * random(nx, 1);
    const MatX sq = random(nx, nx);
    Q = sq * sq.transpose() / nx + MatX::Identity(nx, nx);
    const MatX sr = random(m, m);
    R = sr * sr.transpose() / std::max(m, 1) + MatX::Identity(m, m);
    N = 0.1 * random(nx, m);
    q = random(nx, 1);
    r = random(m, 1);
  }

  void calc(ActionData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    d.xnext = A * x + B * u + c;
    d.cost = 0.5 * x.dot(Q * x) + 0.5 * u.dot(R * u) + x.dot(N * u) + q.dot(x) + r.dot(u);
  }
  void calc_diff(ActionData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    d.Fx = A;
    d.Fu = B;
    d.Lx = Q * x + N * u + q;
    d.Lu = R * u + N.transpose() * x + r;
    d.Lxx = Q;
    d.Luu = R;
    d.Lxu = N;
  }
  std::string name() const override { return "lq"; }
};

// Unicycle: x = (px, py, theta), u = (forward speed, turn rate), explicit Euler with dt.
// Running cost dt (wu |u|^2 + wx |x - goal|^2) / 2; terminal wT |x - goal|^2 / 2.
class UnicycleModel final : public ActionModel {
 public:
  double dt = 0.1, wu = 1.0, wx = 0.0;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();

  UnicycleModel(bool terminal, double wx_in)
      : ActionModel(std::make_shared<VectorState>(3), terminal ? 0 : 2), wx(wx_in) {}

  void calc(ActionData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    const Eigen::Vector3d e = x - goal;
    if (nu() == 0) {
      d.xnext = x;
      d.cost = 0.5 * wx * e.squaredNorm();
      return;
    }
    d.xnext = x + dt * Eigen::Vector3d(u[0] * std::cos(x[2]), u[0] * std::sin(x[2]), u[1]);
    d.cost = dt * 0.5 * (wu * u.squaredNorm() + wx * e.squaredNorm());
  }
  void calc_diff(ActionData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    const Eigen::Vector3d e = x - goal;
    if (nu() == 0) {
      d.Lx = wx * e;
      d.Lxx = wx * MatX::Identity(3, 3);
      return;
    }
    d.Fx.setIdentity();
    d.Fx(0, 2) = -dt * u[0] * std::sin(x[2]);
    d.Fx(1, 2) = dt * u[0] * std::cos(x[2]);
    d.Fu.setZero();
    d.Fu(0, 0) = dt * std::cos(x[2]);
    d.Fu(1, 0) = dt * std::sin(x[2]);
    d.Fu(2, 1) = dt;
    d.Lx = dt * wx * e;
    d.Lu = dt * wu * u;
    d.Lxx = dt * wx * MatX::Identity(3, 3);
    d.Luu = dt * wu * MatX::Identity(2, 2);
    d.Lxu.setZero();
  }
  std::string name() const override { return nu() == 0 ? "unicycle terminal" : "unicycle"; }
};

// Torque-driven pendulum, x = (angle from hanging, rate), semi-implicit Euler; swing-up cost
// toward the upright angle pi. Gauss-Newton Hessians (the dynamics' curvature is ignored).
class PendulumModel final : public ActionModel {
 public:
  double dt = 0.05, g_over_l = 9.81, wu = 0.1, wx = 1.0, wT = 100.0;

  explicit PendulumModel(bool terminal)
      : ActionModel(std::make_shared<VectorState>(2), terminal ? 0 : 1) {}

  void calc(ActionData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    const double e = x[0] - M_PI;
    if (nu() == 0) {
      d.xnext = x;
      d.cost = 0.5 * wT * (e * e + x[1] * x[1]);
      return;
    }
    const double w = x[1] + dt * (-g_over_l * std::sin(x[0]) + u[0]);
    d.xnext = Eigen::Vector2d(x[0] + dt * w, w);
    d.cost = dt * 0.5 * (wu * u[0] * u[0] + wx * (e * e + 0.1 * x[1] * x[1]));
  }
  void calc_diff(ActionData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    const double e = x[0] - M_PI;
    if (nu() == 0) {
      d.Lx = wT * Eigen::Vector2d(e, x[1]);
      d.Lxx = wT * MatX::Identity(2, 2);
      return;
    }
    const double dw_dth = -dt * g_over_l * std::cos(x[0]);
    d.Fx << 1.0 + dt * dw_dth, dt, dw_dth, 1.0;
    d.Fu << dt * dt, dt;
    d.Lx = dt * wx * Eigen::Vector2d(e, 0.1 * x[1]);
    d.Lu = dt * wu * u;
    d.Lxx = dt * wx * Eigen::Vector2d(1.0, 0.1).asDiagonal();
    d.Luu = dt * wu * MatX::Identity(1, 1);
    d.Lxu.setZero();
  }
  std::string name() const override { return nu() == 0 ? "pendulum terminal" : "pendulum"; }
};

// Wraps a model and misbehaves: NaN cost when |u| exceeds `nan_above`, an exception when it
// exceeds `throw_above`, NaN derivatives when `nan_derivatives`.
class FaultyModel final : public ActionModel {
 public:
  std::shared_ptr<const ActionModel> inner;
  double nan_above = std::numeric_limits<double>::infinity();
  double throw_above = std::numeric_limits<double>::infinity();
  bool nan_derivatives = false;
  bool wrong_gradient = false;  // reports the cost gradient with the wrong sign
  bool throw_in_derivatives = false;
  mutable std::atomic<int> faults{0};  // calc calls that threw or gave NaN (from any thread)

  explicit FaultyModel(std::shared_ptr<const ActionModel> m)
      : ActionModel(m->state_ptr(), m->nu()), inner(std::move(m)) {}

  void calc(ActionData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    inner->calc(d, x, u);
    const double size = u.size() > 0 ? u.lpNorm<Eigen::Infinity>() : 0.0;
    if (size > throw_above) {
      ++faults;
      throw std::runtime_error("faulty model: control out of range");
    }
    if (size > nan_above) {
      ++faults;
      d.cost = std::numeric_limits<double>::quiet_NaN();
    }
  }
  void calc_diff(ActionData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    inner->calc_diff(d, x, u);
    if (throw_in_derivatives) throw std::runtime_error("faulty model: derivatives unavailable");
    if (nan_derivatives) d.Fx(0, 0) = std::numeric_limits<double>::quiet_NaN();
    if (wrong_gradient) {
      d.Lx = -d.Lx;
      d.Lu = -d.Lu;
    }
  }
  std::string name() const override { return "faulty " + inner->name(); }
};

}  // namespace mato::ocp::test
