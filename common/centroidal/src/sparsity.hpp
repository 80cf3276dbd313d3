#pragma once
// Sparsity of the constraint Jacobian and of the Lagrangian Hessian, declared once: every block
// asks for the entries it will write and keeps the returned slots.
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace mato::centroidal::detail {

class SparsityBuilder {
 public:
  // Slot of Jacobian entry (row, col); each block owns its rows, so entries never repeat.
  int jacobian_entry(int row, int col) {
    jacobian_rows.push_back(row);
    jacobian_cols.push_back(col);
    return static_cast<int>(jacobian_rows.size()) - 1;
  }
  // Slot of Hessian entry (i, j) in the lower triangle; blocks touching the same pair share it.
  int hessian_entry(int i, int j) {
    const int row = i >= j ? i : j;
    const int col = i >= j ? j : i;
    const std::int64_t key =
        (static_cast<std::int64_t>(row) << 32) | static_cast<std::uint32_t>(col);
    const auto [it, inserted] =
        hessian_index_.try_emplace(key, static_cast<int>(hessian_rows.size()));
    if (inserted) {
      hessian_rows.push_back(row);
      hessian_cols.push_back(col);
    }
    return it->second;
  }

  std::vector<int> jacobian_rows, jacobian_cols;
  std::vector<int> hessian_rows, hessian_cols;

 private:
  std::unordered_map<std::int64_t, int> hessian_index_;
};

}  // namespace mato::centroidal::detail
