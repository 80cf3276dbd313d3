#pragma once
// A node's stage cost as a sum of named terms, l(x, u) = sum_k w_k a_k(r_k(x, u)): each term a
// residual (residual.hpp), an activation (activation.hpp) and a weight. Derivatives are
// Gauss-Newton: l_x = sum_k w_k R_k^T A'_k, l_xx = sum_k w_k R_k^T diag(A''_k) R_k (likewise for
// u and the cross term), accumulated over each residual's own tangent columns only.
//
// Like action models, a CostSum is immutable once built and shared; its CostSumData (one per
// node, from create_data) holds every term's workspace, so an evaluation allocates nothing.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mato/ocp/action_model.hpp"
#include "mato/ocp/activation.hpp"
#include "mato/ocp/residual.hpp"

namespace mato::ocp {

struct CostTerm {
  std::string name;
  std::shared_ptr<const Residual> residual;
  std::shared_ptr<const Activation> activation;
  double weight = 1.0;
};

struct CostTermData {
  CostTermData(const CostTerm& term, SharedData* shared);
  std::unique_ptr<ResidualData> residual;
  ActivationData activation;
  double value = 0.0;  // w a(r) at the last evaluation
  VecX wAr, wArr;      // w A', w diag(A'')
  MatX WRx, WRu;       // diag(w A'') Rx, diag(w A'') Ru
};

struct CostSumData {
  std::vector<CostTermData> terms;  // in the order of CostSum::terms()
  double value = 0.0;               // the sum at the last evaluation
};

class CostSum {
 public:
  CostSum(int ndx, int nu);

  int ndx() const { return ndx_; }
  int nu() const { return nu_; }
  // Adds a term (mato::Error on a repeated name, sizes that do not fit or a negative weight).
  void add(std::string name, std::shared_ptr<const Residual> residual,
           std::shared_ptr<const Activation> activation, double weight = 1.0);
  const std::vector<CostTerm>& terms() const { return terms_; }
  // The term's position in terms(), or -1.
  int find(std::string_view name) const;

  // `shared`: what the node's residuals read (residual.hpp), filled by the node before each
  // evaluation.
  CostSumData create_data(SharedData* shared = nullptr) const;
  // The sum at (x, u); every term's value goes to data.
  double calc(CostSumData& data, const ConstVecRef& x, const ConstVecRef& u) const;
  // Sets out.Lx, Lu, Lxx, Luu, Lxu to the sum's gradient and Gauss-Newton Hessian at (x, u)
  // (and the values, as calc does).
  void calc_diff(CostSumData& data, const ConstVecRef& x, const ConstVecRef& u,
                 ActionData& out) const;
  // A term's value (weight included) at the last evaluation of data (mato::Error if unknown).
  double value(const CostSumData& data, std::string_view name) const;

 private:
  int ndx_, nu_;
  std::vector<CostTerm> terms_;
};

}  // namespace mato::ocp
