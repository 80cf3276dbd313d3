#include "active_factorization.hpp"

#include <Eigen/Jacobi>

namespace mato::qp::detail {
namespace {

constexpr double kReorthogonalizationThreshold = 0.70710678118654752;  // 1 / sqrt(2)

}  // namespace

double project_out_active(Workspace& ws, const VecX& transformed, VecX& coefficients,
                          VecX& projected) {
  const int nf = ws.num_free;
  const int q = ws.num_active;
  auto w = projected.head(nf);
  w = transformed.head(nf);
  if (q == 0) return w.norm();
  const auto basis = ws.Q.topLeftCorner(nf, q);
  auto coef = coefficients.head(q);
  const double length = w.norm();
  coef.noalias() = basis.transpose() * w;
  w.noalias() -= basis * coef;
  const double rho = w.norm();
  // Daniel-Gragg-Kaufman-Stewart criterion: a second pass is needed only when the first one
  // cancelled more than 1 - 1/sqrt(2) of the vector, i.e. lost digits to rounding.
  if (rho >= kReorthogonalizationThreshold * length) return rho;
  auto correction = ws.scratch.head(q);
  correction.noalias() = basis.transpose() * w;
  w.noalias() -= basis * correction;
  coef += correction;
  return w.norm();
}

void append_active(Workspace& ws, double rho, int id, int sign, bool equality, double rhs,
                   double multiplier) {
  const int nf = ws.num_free;
  const int q = ws.num_active;
  ws.Q.col(q).head(nf) = ws.projected.head(nf) / rho;
  ws.R.col(q).head(q) = ws.coefficients.head(q);
  ws.R(q, q) = rho;
  ws.active_id[q] = id;
  ws.active_sign[q] = static_cast<std::int8_t>(sign);
  ws.active_equality[q] = equality ? 1 : 0;
  ws.active_rhs[q] = rhs;
  ws.active_mult[q] = multiplier;
  ws.num_active = q + 1;
}

void remove_active(Workspace& ws, int k) {
  const int nf = ws.num_free;
  const int q = ws.num_active;
  // Shift the later columns of R (and the metadata) left; R becomes upper Hessenberg from
  // column k on, with one subdiagonal entry per shifted column.
  for (int j = k; j + 1 < q; ++j) {
    ws.R.col(j).head(j + 2) = ws.R.col(j + 1).head(j + 2);
    ws.active_id[j] = ws.active_id[j + 1];
    ws.active_sign[j] = ws.active_sign[j + 1];
    ws.active_equality[j] = ws.active_equality[j + 1];
    ws.active_rhs[j] = ws.active_rhs[j + 1];
    ws.active_mult[j] = ws.active_mult[j + 1];
  }
  // Zero each subdiagonal entry with a rotation of rows (j, j+1) of R; rotating columns
  // (j, j+1) of Q by the same angle leaves Q R unchanged.
  for (int j = k; j + 1 < q; ++j) {
    Eigen::JacobiRotation<double> rotation;
    double diagonal = 0.0;
    rotation.makeGivens(ws.R(j, j), ws.R(j + 1, j), &diagonal);
    ws.R(j, j) = diagonal;
    ws.R(j + 1, j) = 0.0;
    if (j + 2 < q) {
      ws.R.block(0, j + 1, q, q - j - 2).applyOnTheLeft(j, j + 1, rotation.adjoint());
    }
    ws.Q.topRows(nf).applyOnTheRight(j, j + 1, rotation);
  }
  ws.num_active = q - 1;
}

void solve_r(const Workspace& ws, VecX& v) {
  const int q = ws.num_active;
  ws.R.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(v.head(q));
}

void solve_r_transposed(const Workspace& ws, VecX& v) {
  const int q = ws.num_active;
  ws.R.topLeftCorner(q, q).triangularView<Eigen::Upper>().transpose().solveInPlace(v.head(q));
}

void solve_l(const Workspace& ws, VecX& v) {
  const int nf = ws.num_free;
  ws.L.topLeftCorner(nf, nf).triangularView<Eigen::Lower>().solveInPlace(v.head(nf));
}

void solve_l_transposed(const Workspace& ws, VecX& v) {
  const int nf = ws.num_free;
  ws.L.topLeftCorner(nf, nf).triangularView<Eigen::Lower>().transpose().solveInPlace(v.head(nf));
}

}  // namespace mato::qp::detail
