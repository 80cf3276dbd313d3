#pragma once
#include <functional>
// The CentroidalNlp seen through Ipopt's TNLP interface, plus what Ipopt hands back.
#include <chrono>

#include <IpTNLP.hpp>

#include "mato/centroidal/nlp.hpp"

namespace mato::centroidal::detail {

class IpoptAdapter final : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  // `duals` (may be null) seeds the bound and constraint multipliers of a warm start.
  IpoptAdapter(const CentroidalNlp& nlp, VecX x0, const WarmStart* duals, double max_wall_time,
               std::function<bool()> keep_going = {});

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override;
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index m, Number* g_scaling) override;
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override;
  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override;
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override;
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow,
                  Index* jCol, Number* values) override;
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m,
              const Number* lambda, bool new_lambda, Index nele_hess, Index* iRow, Index* jCol,
              Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number* g, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number mu, Number d_norm, Number regularization_size,
                             Number alpha_du, Number alpha_pr, Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // After the solve.
  WarmStart point;  // final primal-dual point (the starting point if Ipopt never finalised)
  double objective = 0.0;
  int iterations = 0;
  bool wall_time_exceeded = false;
  bool cancelled = false;  // keep_going said stop

 private:
  const CentroidalNlp& nlp_;
  VecX x0_;
  const WarmStart* duals_;
  double max_wall_time_;
  std::function<bool()> keep_going_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace mato::centroidal::detail
