#include "random_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <Eigen/QR>

namespace mato::qp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

MatX gaussian(Rng& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  MatX a(rows, cols);
  for (double& v : a.reshaped()) v = normal(rng);
  return a;
}

std::vector<int> shuffled_indices(Rng& rng, int count) {
  std::vector<int> indices(static_cast<std::size_t>(count));
  std::iota(indices.begin(), indices.end(), 0);
  std::shuffle(indices.begin(), indices.end(), rng);
  return indices;
}

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

MatX random_spd(Rng& rng, int n, double log10_condition, double scale) {
  const MatX basis = Eigen::HouseholderQR<MatX>(gaussian(rng, n, n)).householderQ();
  VecX eigenvalues(n);
  for (int i = 0; i < n; ++i)
    eigenvalues[i] = scale * std::pow(10.0, -uniform(rng, 0.0, log10_condition));
  MatX p = basis * eigenvalues.asDiagonal() * basis.transpose();
  return 0.5 * (p + p.transpose());
}

Problem random_feasible_qp(Rng& rng, const RandomQpShape& shape, VecX* feasible_point) {
  const int n = shape.n, m = shape.m;
  Problem p(n, m);
  p.P = random_spd(rng, n, shape.log10_condition);
  p.q = shape.pull * gaussian(rng, n, 1);
  p.C = gaussian(rng, m, n);
  const VecX x0 = gaussian(rng, n, 1);
  const VecX c_x0 = p.C * x0;

  const std::vector<int> vars = shuffled_indices(rng, n);
  const int fixed = static_cast<int>(std::lround(shape.fixed_fraction * n));
  const int bounded = static_cast<int>(std::lround(shape.bounded_fraction * n));
  for (int k = 0; k < n; ++k) {
    const int j = vars[k];
    if (k < fixed) {
      p.x_min[j] = p.x_max[j] = x0[j];
    } else if (k < fixed + bounded) {
      const double kind = uniform(rng, 0.0, 1.0);
      if (kind < 0.7) p.x_min[j] = x0[j] - uniform(rng, 0.05, 1.5);
      if (kind > 0.3) p.x_max[j] = x0[j] + uniform(rng, 0.05, 1.5);
    }
  }
  const std::vector<int> rows = shuffled_indices(rng, m);
  const int equalities =
      std::min(static_cast<int>(std::lround(shape.equality_fraction * m)), (n - fixed) / 2);
  const int one_sided = static_cast<int>(std::lround(shape.one_sided_fraction * m));
  for (int k = 0; k < m; ++k) {
    const int i = rows[k];
    const double norm = p.C.row(i).norm();
    if (k < equalities) {
      p.l[i] = p.u[i] = c_x0[i];
    } else if (k < equalities + one_sided) {
      if (uniform(rng, 0.0, 1.0) < 0.5) p.l[i] = c_x0[i] - uniform(rng, 0.0, 1.0) * norm;
      else p.u[i] = c_x0[i] + uniform(rng, 0.0, 1.0) * norm;
    } else {
      p.l[i] = c_x0[i] - uniform(rng, 0.05, 1.0) * norm;
      p.u[i] = c_x0[i] + uniform(rng, 0.05, 1.0) * norm;
    }
  }
  if (feasible_point != nullptr) *feasible_point = x0;
  return p;
}

Problem random_infeasible_qp(Rng& rng, const RandomQpShape& shape, Contradiction contradiction) {
  RandomQpShape s = shape;
  if (contradiction == Contradiction::EmptyConstantRow)
    s.fixed_fraction = std::max(s.fixed_fraction, 0.2);
  VecX x0;
  Problem p = random_feasible_qp(rng, s, &x0);
  const int m = p.num_constraints(), n = p.num_variables();
  const std::vector<int> rows = shuffled_indices(rng, m);
  const int r1 = rows[0], r2 = rows[1], r3 = rows[2];
  const auto set_row = [&](int i, const VecX& a, double lower, double upper) {
    p.C.row(i) = a.transpose();
    p.l[i] = lower;
    p.u[i] = upper;
  };
  switch (contradiction) {
    case Contradiction::OpposedRows: {
      const VecX a = gaussian(rng, n, 1);
      const double t = a.dot(x0), scale = uniform(rng, 0.5, 3.0);
      set_row(r1, a, t + 1.0, kInf);              // a'x >= t + 1
      set_row(r2, -scale * a, -scale * t, kInf);  // a'x <= t
      break;
    }
    case Contradiction::SumOfRows: {
      const VecX c1 = gaussian(rng, n, 1), c2 = gaussian(rng, n, 1);
      const double t1 = c1.dot(x0), t2 = c2.dot(x0);
      set_row(r1, c1, t1 + 1.0, kInf);
      set_row(r2, c2, t2 + 1.0, kInf);
      set_row(r3, c1 + c2, -kInf, t1 + t2 + 1.5);
      break;
    }
    case Contradiction::BoundsVersusRow: {
      std::vector<int> vars;
      for (int j : shuffled_indices(rng, n))
        if (p.x_min[j] != p.x_max[j] && vars.size() < 3) vars.push_back(j);
      VecX a = VecX::Zero(n);
      double reach = 0.0;
      for (int j : vars) {
        p.x_min[j] = x0[j] - 0.5;
        p.x_max[j] = x0[j] + 0.5;
        a[j] = 1.0;
        reach += p.x_max[j];
      }
      set_row(r1, a, reach + 1.0, kInf);
      break;
    }
    case Contradiction::InconsistentEqualities: {
      const VecX e1 = gaussian(rng, n, 1), e2 = gaussian(rng, n, 1);
      const double b1 = e1.dot(x0), b2 = e2.dot(x0);
      set_row(r1, e1, b1, b1);
      set_row(r2, e2, b2, b2);
      set_row(r3, e1 + e2, b1 + b2 + 1.0, b1 + b2 + 1.0);
      break;
    }
    case Contradiction::EmptyConstantRow: {
      VecX a = VecX::Zero(n);
      for (int j = 0; j < n; ++j)
        if (p.x_min[j] == p.x_max[j]) a[j] = uniform(rng, -1.0, 1.0);
      const double value = a.dot(x0);
      set_row(r1, a, value + 1.0, value + 2.0);
      break;
    }
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// MPC-shaped problems.

namespace {

// State layout of the augmented full-centroidal state (eq. 8 with small-angle base rotation).
constexpr int kLinear = 0, kAngular = 3, kPosition = 6, kRotation = 9, kJoints = 12,
              kJointRates = 24, kGravity = 36, kStates = 37;
constexpr double kFriction = 0.6;
constexpr double kMinNormal = 2.0, kMaxNormal = 150.0;          // N, normal-force row
constexpr double kMaxTangential = 200.0, kMaxVertical = 250.0;  // N, loose variable bounds
constexpr double kMaxJointAcceleration = 20.0;                  // rad/s^2

// Deterministic "noise" in [-1, 1] from integers, so that problem_at(t) is a pure function.
double hashed_noise(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  std::uint64_t h = seed ^ (a * 0x9E3779B97F4A7C15ull) ^ (b * 0xC2B2AE3D27D4EB4Full);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) / static_cast<double>(1ull << 52) - 1.0;
}

Vec3 foot_offset(int step, int foot, double dt) {
  const double x = (foot < 2 ? 0.19 : -0.19), y = (foot % 2 == 0 ? -0.11 : 0.11);
  const double phase = 2.0 * M_PI * 1.5 * step * dt;
  return {x + 0.02 * std::sin(phase + foot), y, -0.28 + 0.01 * std::cos(phase)};
}

VecX reference_state(int step, double dt) {
  const double t = step * dt, w = 2.0 * M_PI;
  VecX x = VecX::Zero(kStates);
  x[kLinear + 2] = 0.3 * std::sin(w * t);
  x[kAngular + 2] = 1.5 * std::sin(w * t);
  x[kPosition + 2] = 0.28 + 0.02 * std::sin(w * t);
  x[kRotation + 2] = 0.4 * (1.0 - std::cos(w * t));
  for (int j = 0; j < 12; ++j) {
    x[kJoints + j] = 0.2 * std::sin(w * t + j);
    x[kJointRates + j] = 0.2 * w * std::cos(w * t + j);
  }
  x[kGravity] = 9.81;
  return x;
}

}  // namespace

MpcScenario::MpcScenario(std::uint64_t seed, int horizon, SwingForces swing)
    : horizon_(horizon), swing_(swing), seed_(seed) {
  Rng rng(seed);
  joint_to_base_ = 0.05 * gaussian(rng, 3, 12);
  const Vec3 inertia(0.07, 0.26, 0.24);
  inertia_inverse_ = inertia.cwiseInverse().asDiagonal();
}

bool MpcScenario::in_stance(int step, int foot) {
  // 8-step cycle: 2 steps all feet down, 2 steps FR + HL, 2 steps all down, 2 steps FL + HR.
  const int phase = step % 8;
  if (phase < 2 || (phase >= 4 && phase < 6)) return true;
  const bool diagonal_a = foot == 0 || foot == 3;
  return phase < 4 ? diagonal_a : !diagonal_a;
}

void MpcScenario::problem_at(int tick, Problem& out) const {
  const int h = horizon_, n = num_variables(), m = num_constraints();
  if (out.num_variables() != n || out.num_constraints() != m) out = Problem(n, m);

  // Per-step dynamics x+ = A x + B_k u (Euler), condensed into X = Phi x0 + Gamma U.
  MatX a = MatX::Identity(kStates, kStates);
  a.block<3, 1>(kLinear, kGravity) = -dt_ * mass_ * Vec3::UnitZ();
  a.block<3, 3>(kPosition, kLinear) = dt_ / mass_ * Mat3::Identity();
  a.block<3, 3>(kRotation, kAngular) = dt_ * inertia_inverse_;
  a.block<3, 12>(kRotation, kJointRates) = -dt_ * joint_to_base_;
  a.block<12, 12>(kJoints, kJointRates) = dt_ * MatX::Identity(12, 12);

  MatX phi(kStates * h, kStates);
  MatX gamma = MatX::Zero(kStates * h, n);
  for (int k = 0; k < h; ++k) {
    MatX b = MatX::Zero(kStates, kVariablesPerStep);
    for (int foot = 0; foot < 4; ++foot) {
      b.block<3, 3>(kLinear, 3 * foot) = dt_ * Mat3::Identity();
      b.block<3, 3>(kAngular, 3 * foot) = dt_ * skew(foot_offset(tick + k, foot, dt_));
    }
    b.block<12, 12>(kJointRates, 12) = dt_ * MatX::Identity(12, 12);
    if (k == 0) {
      phi.topRows(kStates) = a;
    } else {
      phi.middleRows(kStates * k, kStates) = a * phi.middleRows(kStates * (k - 1), kStates);
      gamma.block(kStates * k, 0, kStates, kVariablesPerStep * k) =
          a * gamma.block(kStates * (k - 1), 0, kStates, kVariablesPerStep * k);
    }
    gamma.block(kStates * k, kVariablesPerStep * k, kStates, kVariablesPerStep) = b;
  }

  VecX weights(kStates);
  weights << VecX::Constant(3, 1.0), VecX::Constant(3, 5.0), 1e3, 1e3, 2e3, VecX::Constant(3, 2e3),
      VecX::Constant(12, 50.0), VecX::Constant(12, 0.5), 0.0;
  VecX input_weights(kVariablesPerStep);
  input_weights << VecX::Constant(12, 1e-4), VecX::Constant(12, 1e-3);

  VecX x0 = reference_state(tick, dt_);
  for (int s = 0; s < kGravity; ++s) x0[s] += 0.02 * hashed_noise(seed_, tick, s);
  VecX residual(kStates * h);  // Phi x0 - X_ref
  MatX weighted_gamma(kStates * h, n);
  for (int k = 0; k < h; ++k) {
    residual.segment(kStates * k, kStates) =
        phi.middleRows(kStates * k, kStates) * x0 - reference_state(tick + k + 1, dt_);
    weighted_gamma.middleRows(kStates * k, kStates) =
        weights.asDiagonal() * gamma.middleRows(kStates * k, kStates);
  }
  MatX p = 2.0 * gamma.transpose() * weighted_gamma;
  for (int k = 0; k < h; ++k)
    p.diagonal().segment(kVariablesPerStep * k, kVariablesPerStep) += 2.0 * input_weights;
  out.P = 0.5 * (p + p.transpose());
  out.q = 2.0 * weighted_gamma.transpose() * residual;

  out.C.setZero();
  for (int k = 0; k < h; ++k) {
    for (int foot = 0; foot < 4; ++foot) {
      const int v = kVariablesPerStep * k + 3 * foot;  // fx, fy, fz
      const int r = kRowsPerStep * k + 5 * foot;
      const bool stance = in_stance(tick + k, foot);
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        out.C(r + side, v) = sign;  // +-fx - mu fz <= 0
        out.C(r + side, v + 2) = -kFriction;
        out.C(r + 2 + side, v + 1) = sign;  // +-fy - mu fz <= 0
        out.C(r + 2 + side, v + 2) = -kFriction;
      }
      for (int i = 0; i < 4; ++i) {
        out.l[r + i] = -kInf;
        out.u[r + i] = 0.0;
      }
      out.C(r + 4, v + 2) = 1.0;  // normal force
      out.l[r + 4] = stance ? kMinNormal : 0.0;
      out.u[r + 4] = stance ? kMaxNormal : 0.0;
      const bool fixed = !stance && swing_ == SwingForces::Bounds;
      for (int axis = 0; axis < 3; ++axis) {
        const double limit = axis == 2 ? kMaxVertical : kMaxTangential;
        out.x_min[v + axis] = fixed ? 0.0 : (axis == 2 ? 0.0 : -limit);
        out.x_max[v + axis] = fixed ? 0.0 : limit;
      }
    }
    for (int j = 0; j < 12; ++j) {
      out.x_min[kVariablesPerStep * k + 12 + j] = -kMaxJointAcceleration;
      out.x_max[kVariablesPerStep * k + 12 + j] = kMaxJointAcceleration;
    }
  }
}

}  // namespace mato::qp::testing
