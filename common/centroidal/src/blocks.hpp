#pragma once
// The pieces the NLP is assembled from: constraint blocks (a few rows over a few variables,
// usually one knot or one interval) and cost blocks. Each declares its sparsity once and then
// writes into its own slots.
#include <vector>

#include "sparsity.hpp"

namespace mato::centroidal::detail {

class ConstraintBlock {
 public:
  virtual ~ConstraintBlock() = default;
  virtual int rows() const = 0;
  // The variables the rows depend on (for the fixed-value check and the diagnosis).
  virtual std::vector<int> variables() const = 0;
  // Registers the Jacobian and Hessian entries; rows are first_row .. first_row + rows() - 1.
  virtual void declare(int first_row, SparsityBuilder& sparsity) = 0;
  // Writes g[first_row ..]; false if the rows cannot be evaluated at x.
  virtual bool evaluate(const double* x, double* g) const = 0;
  // Writes the block's Jacobian slots.
  virtual void jacobian(const double* x, double* values) const = 0;
  // Adds sum_i lambda[first_row + i] d2g_i into the block's Hessian slots (linear blocks: none).
  virtual void hessian(const double* /*x*/, const double* /*lambda*/, double* /*values*/) const {}
};

class CostBlock {
 public:
  virtual ~CostBlock() = default;
  virtual void declare(SparsityBuilder& sparsity) = 0;
  virtual double value(const double* x) const = 0;
  virtual void add_gradient(const double* x, double* gradient) const = 0;
  virtual void add_hessian(const double* x, double factor, double* values) const = 0;
};

}  // namespace mato::centroidal::detail
