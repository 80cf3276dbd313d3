#include "mato/ocp/shooting_problem.hpp"

#include "mato/core/error.hpp"

namespace mato::ocp {

ProblemData::ProblemData(const ShootingProblem& problem) {
  running.reserve(static_cast<std::size_t>(problem.horizon()));
  for (const auto& m : problem.running_models()) running.push_back(m->create_data());
  terminal = problem.terminal().create_data();
}

ShootingProblem::ShootingProblem(VecX x0, std::vector<ModelPtr> running, ModelPtr terminal)
    : x0_(std::move(x0)), running_(std::move(running)), terminal_(std::move(terminal)) {
  ensure(terminal_ != nullptr, "ShootingProblem: terminal model is null");
  const int nx = terminal_->state().nx();
  const int ndx = terminal_->state().ndx();
  for (std::size_t t = 0; t < running_.size(); ++t) {
    ensure(running_[t] != nullptr, "ShootingProblem: running model {} is null", t);
    const State& s = running_[t]->state();
    ensure(s.nx() == nx && s.ndx() == ndx,
           "ShootingProblem: node {} ('{}') has state dimensions nx = {}, ndx = {}; the "
           "terminal model has {}, {}",
           t, running_[t]->name(), s.nx(), s.ndx(), nx, ndx);
  }
  ensure(x0_.size() == nx, "ShootingProblem: x0 has {} entries, the state has nx = {}", x0_.size(),
         nx);
  ensure(x0_.allFinite(), "ShootingProblem: x0 is not finite");
}

void ShootingProblem::check_sizes(const std::vector<VecX>& xs, const std::vector<VecX>& us) const {
  const int T = horizon();
  ensure(static_cast<int>(xs.size()) == T + 1, "shooting problem: {} states given, expected {}",
         xs.size(), T + 1);
  ensure(static_cast<int>(us.size()) == T, "shooting problem: {} controls given, expected {}",
         us.size(), T);
  const int nx = state().nx();
  for (int t = 0; t <= T; ++t) {
    ensure(xs[t].size() == nx, "shooting problem: state {} has {} entries, expected {}", t,
           xs[t].size(), nx);
    ensure(xs[t].allFinite(), "shooting problem: state {} is not finite", t);
  }
  for (int t = 0; t < T; ++t) {
    ensure(us[t].size() == running(t).nu(),
           "shooting problem: control {} ('{}') has {} entries, expected {}", t, running(t).name(),
           us[t].size(), running(t).nu());
    ensure(us[t].allFinite(), "shooting problem: control {} is not finite", t);
  }
}

double ShootingProblem::calc(ProblemData& data, const std::vector<VecX>& xs,
                             const std::vector<VecX>& us, Executor& executor) const {
  const int T = horizon();
  executor.parallel_for(T + 1, [&](int t) {
    if (t < T) {
      running_[t]->calc(*data.running[t], xs[t], us[t]);
    } else {
      terminal_->calc(*data.terminal, xs[T], VecX());
    }
  });
  double cost = data.terminal->cost;
  for (int t = 0; t < T; ++t) cost += data.running[t]->cost;
  return cost;
}

void ShootingProblem::calc_diff(ProblemData& data, const std::vector<VecX>& xs,
                                const std::vector<VecX>& us, Executor& executor) const {
  const int T = horizon();
  executor.parallel_for(T + 1, [&](int t) {
    if (t < T) {
      running_[t]->calc_diff(*data.running[t], xs[t], us[t]);
    } else {
      terminal_->calc_diff(*data.terminal, xs[T], VecX());
    }
  });
}

double ShootingProblem::rollout(ProblemData& data, const std::vector<VecX>& us,
                                std::vector<VecX>& xs) const {
  const int T = horizon();
  ensure(static_cast<int>(us.size()) == T, "rollout: {} controls given, expected {}", us.size(), T);
  xs.resize(static_cast<std::size_t>(T + 1));
  xs[0] = x0_;
  double cost = 0.0;
  for (int t = 0; t < T; ++t) {
    running_[t]->calc(*data.running[t], xs[t], us[t]);
    xs[t + 1] = data.running[t]->xnext;
    cost += data.running[t]->cost;
  }
  terminal_->calc(*data.terminal, xs[T], VecX());
  return cost + data.terminal->cost;
}

std::vector<VecX> ShootingProblem::constant_states() const {
  return std::vector<VecX>(static_cast<std::size_t>(horizon() + 1), x0_);
}

std::vector<VecX> ShootingProblem::zero_controls() const {
  std::vector<VecX> us;
  us.reserve(running_.size());
  for (const auto& m : running_) us.push_back(VecX::Zero(m->nu()));
  return us;
}

}  // namespace mato::ocp
