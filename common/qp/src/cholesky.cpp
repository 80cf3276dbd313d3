#include "cholesky.hpp"

#include <cmath>

namespace mato::qp::detail {

int cholesky_in_place(Eigen::Ref<MatX> a, double min_pivot) {
  const Eigen::Index n = a.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    // a(j:n, j) -= L(j:n, 0:j) L(j, 0:j)'
    if (j > 0)
      a.col(j).tail(n - j).noalias() -= a.block(j, 0, n - j, j) * a.row(j).head(j).transpose();
    const double pivot = a(j, j);
    if (!(pivot > min_pivot)) return static_cast<int>(j);
    const double diagonal = std::sqrt(pivot);
    a(j, j) = diagonal;
    a.col(j).tail(n - j - 1) /= diagonal;
  }
  return -1;
}

}  // namespace mato::qp::detail
