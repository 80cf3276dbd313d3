#include "linear_blocks.hpp"

#include <cmath>

namespace mato::centroidal::detail {
namespace {

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return S;
}

Vec3 at(const double* x, int i) { return Vec3(x[i], x[i + 1], x[i + 2]); }

}  // namespace

// ---- LinearConstraint ------------------------------------------------------------------------

std::vector<int> LinearConstraint::variables() const {
  std::vector<int> out;
  for (const LinearRow& row : rows_)
    for (const auto& [index, coefficient] : row.terms) out.push_back(index);
  return out;
}

void LinearConstraint::declare(int first_row, SparsityBuilder& sparsity) {
  first_row_ = first_row;
  slots_.clear();
  for (std::size_t r = 0; r < rows_.size(); ++r)
    for (const auto& [index, coefficient] : rows_[r].terms)
      slots_.push_back(sparsity.jacobian_entry(first_row + static_cast<int>(r), index));
}

bool LinearConstraint::evaluate(const double* x, double* g) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    double sum = 0.0;
    for (const auto& [index, coefficient] : rows_[r].terms) sum += coefficient * x[index];
    g[first_row_ + static_cast<int>(r)] = sum;
  }
  return true;
}

void LinearConstraint::jacobian(const double*, double* values) const {
  std::size_t k = 0;
  for (const LinearRow& row : rows_)
    for (const auto& term : row.terms) values[slots_[k++]] = term.second;
}

// ---- FrictionRows ----------------------------------------------------------------------------

Eigen::Matrix<double, FrictionRows::kRows, 3> FrictionRows::coefficients(
    const motion::Terrain& terrain, double mu, double x, double y) {
  const Vec3 n = terrain.normal(x, y);
  // Tangents: the world x axis projected on the surface (y if the normal is horizontal).
  Vec3 t1 = Vec3::UnitX() - n.x() * n;
  if (t1.norm() < 1e-6) t1 = Vec3::UnitY() - n.y() * n;
  t1.normalize();
  const Vec3 t2 = n.cross(t1);
  Eigen::Matrix<double, kRows, 3> A;
  A.row(0) = n.transpose();
  A.row(1) = (t1 - mu * n).transpose();
  A.row(2) = (-t1 - mu * n).transpose();
  A.row(3) = (t2 - mu * n).transpose();
  A.row(4) = (-t2 - mu * n).transpose();
  return A;
}

void FrictionRows::declare(int first_row, SparsityBuilder& sparsity) {
  first_row_ = first_row;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < 3; ++c) slots_[r][c] = sparsity.jacobian_entry(first_row + r, f_ + c);
}

bool FrictionRows::evaluate(const double* x, double* g) const {
  const auto A = coefficients(*terrain_, mu_, x[p_], x[p_ + 1]);
  const Eigen::Matrix<double, kRows, 1> rows = A * at(x, f_);
  for (int r = 0; r < kRows; ++r) g[first_row_ + r] = rows[r];
  return true;
}

void FrictionRows::jacobian(const double* x, double* values) const {
  const auto A = coefficients(*terrain_, mu_, x[p_], x[p_ + 1]);
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < 3; ++c) values[slots_[r][c]] = A(r, c);
}

// ---- TerrainHeightRow ------------------------------------------------------------------------

void TerrainHeightRow::declare(int first_row, SparsityBuilder& sparsity) {
  first_row_ = first_row;
  for (int c = 0; c < 3; ++c) slots_[c] = sparsity.jacobian_entry(first_row, p_ + c);
}

bool TerrainHeightRow::evaluate(const double* x, double* g) const {
  const motion::TerrainPoint point = terrain_->at(x[p_], x[p_ + 1]);
  if (!point.supported) return false;
  g[first_row_] = x[p_ + 2] - point.height;
  return true;
}

void TerrainHeightRow::jacobian(const double* x, double* values) const {
  const Eigen::Vector2d gradient = terrain_->height_gradient(x[p_], x[p_ + 1]);
  values[slots_[0]] = -gradient.x();
  values[slots_[1]] = -gradient.y();
  values[slots_[2]] = 1.0;
}

// ---- MomentRows ------------------------------------------------------------------------------

std::vector<int> MomentRows::variables() const {
  std::vector<int> out;
  for (int c = 0; c < 3; ++c) {
    out.push_back(r_ + c);
    out.push_back(l_dot_ + c);
  }
  for (const auto& [p, f] : feet_)
    for (int c = 0; c < 3; ++c) {
      out.push_back(p + c);
      out.push_back(f + c);
    }
  return out;
}

void MomentRows::declare(int first_row, SparsityBuilder& s) {
  first_row_ = first_row;
  jac_p_.assign(feet_.size(), {});
  jac_f_.assign(feet_.size(), {});
  hess_pf_.assign(feet_.size(), {});
  hess_rf_.assign(feet_.size(), {});
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      jac_l_dot_[a][b] = s.jacobian_entry(first_row + a, l_dot_ + b);
      if (!feet_.empty()) jac_r_[a][b] = s.jacobian_entry(first_row + a, r_ + b);
      for (std::size_t j = 0; j < feet_.size(); ++j) {
        jac_p_[j][a][b] = s.jacobian_entry(first_row + a, feet_[j].first + b);
        jac_f_[j][a][b] = s.jacobian_entry(first_row + a, feet_[j].second + b);
        hess_pf_[j][a][b] = s.hessian_entry(feet_[j].first + a, feet_[j].second + b);
        hess_rf_[j][a][b] = s.hessian_entry(r_ + a, feet_[j].second + b);
      }
    }
  }
}

bool MomentRows::evaluate(const double* x, double* g) const {
  const Vec3 r = at(x, r_);
  Vec3 c = at(x, l_dot_);
  for (const auto& [p, f] : feet_) c -= (at(x, p) - r).cross(at(x, f));
  for (int a = 0; a < 3; ++a) g[first_row_ + a] = c[a];
  return true;
}

void MomentRows::jacobian(const double* x, double* values) const {
  const Vec3 r = at(x, r_);
  Mat3 d_r = Mat3::Zero();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) values[jac_l_dot_[a][b]] = a == b ? 1.0 : 0.0;
  for (std::size_t j = 0; j < feet_.size(); ++j) {
    const Vec3 f = at(x, feet_[j].second);
    const Vec3 d = at(x, feet_[j].first) - r;
    // c = dl/dt - d x f: dc/dp = [f]x, dc/dr = -[f]x, dc/df = -[d]x.
    const Mat3 d_p = skew(f);
    const Mat3 d_f = -skew(d);
    d_r -= d_p;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        values[jac_p_[j][a][b]] = d_p(a, b);
        values[jac_f_[j][a][b]] = d_f(a, b);
      }
  }
  if (!feet_.empty())
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) values[jac_r_[a][b]] = d_r(a, b);
}

void MomentRows::hessian(const double*, const double* lambda, double* values) const {
  // lambda . c = lambda . dl/dt + sum_j d_j^T [lambda]x f_j, so d2/dp df = [lambda]x and
  // d2/dr df = -[lambda]x.
  const Mat3 L = skew(at(lambda, first_row_));
  for (std::size_t j = 0; j < feet_.size(); ++j)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        values[hess_pf_[j][a][b]] += L(a, b);
        values[hess_rf_[j][a][b]] -= L(a, b);
      }
}

// ---- QuadraticCost ---------------------------------------------------------------------------

void QuadraticCost::declare(SparsityBuilder& s) {
  slots_.assign(terms_.size(), {});
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    const auto& terms = terms_[t].terms;
    for (std::size_t a = 0; a < terms.size(); ++a)
      for (std::size_t b = 0; b <= a; ++b)
        slots_[t].push_back(s.hessian_entry(terms[a].first, terms[b].first));
  }
}

double QuadraticCost::value(const double* x) const {
  double sum = 0.0;
  for (const QuadraticTerm& term : terms_) {
    double residual = -term.target;
    for (const auto& [index, coefficient] : term.terms) residual += coefficient * x[index];
    sum += term.weight * residual * residual;
  }
  return sum;
}

void QuadraticCost::add_gradient(const double* x, double* gradient) const {
  for (const QuadraticTerm& term : terms_) {
    double residual = -term.target;
    for (const auto& [index, coefficient] : term.terms) residual += coefficient * x[index];
    for (const auto& [index, coefficient] : term.terms)
      gradient[index] += 2.0 * term.weight * residual * coefficient;
  }
}

void QuadraticCost::add_hessian(const double*, double factor, double* values) const {
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    const auto& terms = terms_[t].terms;
    const double w = 2.0 * factor * terms_[t].weight;
    std::size_t k = 0;
    for (std::size_t a = 0; a < terms.size(); ++a)
      for (std::size_t b = 0; b <= a; ++b)
        values[slots_[t][k++]] += w * terms[a].second * terms[b].second;
  }
}

}  // namespace mato::centroidal::detail
