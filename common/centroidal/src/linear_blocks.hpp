#pragma once
// Blocks whose derivatives are written by hand: linear rows, the contact-force rows whose
// coefficients follow the terrain under the foot, the terrain height, the bilinear moment of the
// contact forces, and quadratic costs.
#include <array>
#include <utility>
#include <vector>

#include "blocks.hpp"
#include "mato/core/types.hpp"
#include "mato/motion/terrain.hpp"

namespace mato::centroidal::detail {

// One row sum_k a_k x_{i_k} with constant coefficients.
struct LinearRow {
  std::vector<std::pair<int, double>> terms;
};

class LinearConstraint final : public ConstraintBlock {
 public:
  explicit LinearConstraint(std::vector<LinearRow> rows) : rows_(std::move(rows)) {}
  int rows() const override { return static_cast<int>(rows_.size()); }
  std::vector<int> variables() const override;
  void declare(int first_row, SparsityBuilder& sparsity) override;
  bool evaluate(const double* x, double* g) const override;
  void jacobian(const double* x, double* values) const override;

 private:
  std::vector<LinearRow> rows_;
  int first_row_ = 0;
  std::vector<int> slots_;
};

// (3g)-(3h) for one stance foot: n.f in [0, f_max] and the four faces (+-t_i - mu n).f <= 0 of
// the friction pyramid, n the terrain normal at the foot's (x, y). The terrain is planar
// piecewise, so n does not vary with the foot position where it is defined: the rows are
// differentiated in f only. Inputs: p (x, y read), f.
class FrictionRows final : public ConstraintBlock {
 public:
  static constexpr int kRows = 5;
  FrictionRows(const motion::Terrain& terrain, double friction, int p_index, int f_index)
      : terrain_(&terrain), mu_(friction), p_(p_index), f_(f_index) {}
  int rows() const override { return kRows; }
  std::vector<int> variables() const override { return {f_, f_ + 1, f_ + 2}; }
  void declare(int first_row, SparsityBuilder& sparsity) override;
  bool evaluate(const double* x, double* g) const override;
  void jacobian(const double* x, double* values) const override;

  // Row coefficients (5 x 3) at the foot position (x, y).
  static Eigen::Matrix<double, kRows, 3> coefficients(const motion::Terrain& terrain, double mu,
                                                      double x, double y);

 private:
  const motion::Terrain* terrain_;
  double mu_;
  int p_, f_;
  int first_row_ = 0;
  std::array<std::array<int, 3>, kRows> slots_{};
};

// (3k) for one stance foot: p_z - h(p_x, p_y) = 0 (h piecewise linear: no second derivative).
class TerrainHeightRow final : public ConstraintBlock {
 public:
  TerrainHeightRow(const motion::Terrain& terrain, int p_index) : terrain_(&terrain), p_(p_index) {}
  int rows() const override { return 1; }
  std::vector<int> variables() const override { return {p_, p_ + 1, p_ + 2}; }
  void declare(int first_row, SparsityBuilder& sparsity) override;
  bool evaluate(const double* x, double* g) const override;
  void jacobian(const double* x, double* values) const override;

 private:
  const motion::Terrain* terrain_;
  int p_;
  int first_row_ = 0;
  std::array<int, 3> slots_{};
};

// (3a) row 2: dl/dt - sum_j (p_j - r) x f_j = 0 over the stance feet of a knot (swing forces
// are fixed at zero and drop out).
class MomentRows final : public ConstraintBlock {
 public:
  MomentRows(int r_index, int l_dot_index, std::vector<std::pair<int, int>> feet)
      : r_(r_index), l_dot_(l_dot_index), feet_(std::move(feet)) {}
  int rows() const override { return 3; }
  std::vector<int> variables() const override;
  void declare(int first_row, SparsityBuilder& sparsity) override;
  bool evaluate(const double* x, double* g) const override;
  void jacobian(const double* x, double* values) const override;
  void hessian(const double* x, const double* lambda, double* values) const override;

 private:
  int r_, l_dot_;
  std::vector<std::pair<int, int>> feet_;  // (p index, f index)
  int first_row_ = 0;
  std::array<std::array<int, 3>, 3> jac_l_dot_{}, jac_r_{};
  std::vector<std::array<std::array<int, 3>, 3>> jac_p_, jac_f_;
  // Hessian slots of (p_j, f_j) and (r, f_j) pairs, 3 x 3 each.
  std::vector<std::array<std::array<int, 3>, 3>> hess_pf_, hess_rf_;
};

// sum_k weight_k (sum_i a_ki x_i - b_k)^2.
struct QuadraticTerm {
  std::vector<std::pair<int, double>> terms;
  double target = 0.0;
  double weight = 0.0;
};

class QuadraticCost final : public CostBlock {
 public:
  explicit QuadraticCost(std::vector<QuadraticTerm> terms) : terms_(std::move(terms)) {}
  void declare(SparsityBuilder& sparsity) override;
  double value(const double* x) const override;
  void add_gradient(const double* x, double* gradient) const override;
  void add_hessian(const double* x, double factor, double* values) const override;

 private:
  std::vector<QuadraticTerm> terms_;
  std::vector<std::vector<int>> slots_;  // per term, lower triangle of its pairs, row-major
};

}  // namespace mato::centroidal::detail
