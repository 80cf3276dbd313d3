#pragma once
// A multiple-shooting optimal-control problem: an initial state x0, T running action models
// (node t maps x_t, u_t to x_{t+1} and costs l_t) and a terminal model (cost of x_T):
//
//   min_{xs, us}  sum_t l_t(x_t, u_t) + l_T(x_T)   s.t.  x_0 = x0,  x_{t+1} = f_t(x_t, u_t).
//
// The models are shared and immutable; ProblemData holds one workspace per node.
#include <memory>
#include <vector>

#include "mato/ocp/action_model.hpp"
#include "mato/ocp/executor.hpp"

namespace mato::ocp {

using ModelPtr = std::shared_ptr<const ActionModel>;

class ShootingProblem;

struct ProblemData {
  explicit ProblemData(const ShootingProblem& problem);
  std::vector<std::unique_ptr<ActionData>> running;
  std::unique_ptr<ActionData> terminal;
};

class ShootingProblem {
 public:
  // Throws mato::Error if a model is null, x0 has the wrong size, or consecutive models do not
  // share the state dimensions.
  ShootingProblem(VecX x0, std::vector<ModelPtr> running, ModelPtr terminal);

  int horizon() const { return static_cast<int>(running_.size()); }
  const VecX& x0() const { return x0_; }
  const ActionModel& running(int t) const { return *running_.at(static_cast<std::size_t>(t)); }
  const ActionModel& terminal() const { return *terminal_; }
  const std::vector<ModelPtr>& running_models() const { return running_; }
  const ModelPtr& terminal_model() const { return terminal_; }
  const State& state() const { return terminal_->state(); }

  // Throws mato::Error naming the first node whose x or u has the wrong size or is not finite.
  void check_sizes(const std::vector<VecX>& xs, const std::vector<VecX>& us) const;

  // Every node at (xs[t], us[t]): fills xnext and cost of each data; returns the total cost.
  // Nodes are independent, so they run on the executor.
  double calc(ProblemData& data, const std::vector<VecX>& xs, const std::vector<VecX>& us,
              Executor& executor) const;
  // Derivatives at every node (after calc at the same point).
  void calc_diff(ProblemData& data, const std::vector<VecX>& xs, const std::vector<VecX>& us,
                 Executor& executor) const;
  // Simulates from x0 with the controls: xs[0] = x0, xs[t+1] = f_t(xs[t], us[t]) (sequential).
  // Returns the total cost; data holds the nodes' evaluations.
  double rollout(ProblemData& data, const std::vector<VecX>& us, std::vector<VecX>& xs) const;

  // Initial guesses of the right sizes: every state x0, every control zero.
  std::vector<VecX> constant_states() const;
  std::vector<VecX> zero_controls() const;

 private:
  VecX x0_;
  std::vector<ModelPtr> running_;
  ModelPtr terminal_;
};

}  // namespace mato::ocp
