#pragma once
// Test problems for mato::qp, built so that their answer or their infeasibility is known by
// construction. Shared by the unit tests and bench_qp.
#include <random>

#include "mato/qp/problem.hpp"

namespace mato::qp::testing {

using Rng = std::mt19937_64;

struct RandomQpShape {
  int n = 20;
  int m = 30;
  double equality_fraction = 0.1;   // rows with l = u
  double one_sided_fraction = 0.4;  // rows with one infinite side
  double bounded_fraction = 0.6;    // variables with finite bounds
  double fixed_fraction = 0.0;      // variables with x_min = x_max
  double log10_condition = 3.0;     // eigenvalues of P log-uniform over this many decades
  double pull = 10.0;               // size of q relative to P: makes constraints bind
};

// Random symmetric matrix with eigenvalues log-uniform in [10^-log10_condition, 1] * scale.
MatX random_spd(Rng& rng, int n, double log10_condition, double scale = 1.0);

// P = random_spd, C, q Gaussian; l, u, x_min, x_max placed around a random point x0 so the
// problem is feasible (x0 is a feasible point; `feasible_point` receives it if not null).
Problem random_feasible_qp(Rng& rng, const RandomQpShape& shape, VecX* feasible_point = nullptr);

// Provably infeasible variants of random_feasible_qp; each hides a contradiction among
// otherwise satisfiable constraints.
enum class Contradiction {
  OpposedRows,             // a'x >= 1 and (-s a)'x >= 0
  SumOfRows,               // c1'x >= 1, c2'x >= 1, (c1 + c2)'x <= 1.5
  BoundsVersusRow,         // 0 <= x_j <= 1 on a subset S, sum_S x_j >= |S| + 1
  InconsistentEqualities,  // e1'x = b1, e2'x = b2, (e1 + e2)'x = b1 + b2 + 1
  EmptyConstantRow,        // a row whose every coefficient multiplies a fixed variable, violated
};
Problem random_infeasible_qp(Rng& rng, const RandomQpShape& shape, Contradiction contradiction);

// A condensed MPC in the shape of the paper's eqs. 8-11 for a 9 kg quadruped: per step 12
// contact forces (FR, FL, HR, HL, xyz) and 12 joint accelerations; state = centroidal
// momentum, base pose, joint positions and velocities, gravity; Euler steps of `dt`. Per foot
// and step: four friction-pyramid rows and one normal-force row; variable bounds on joint
// accelerations and forces. Feet in swing get zero force, through zero-width bounds
// (Bounds) or through the rows alone (Rows: normal row fixed to 0, pyramid forces fx = fy = 0).
class MpcScenario {
 public:
  enum class SwingForces { Bounds, Rows };
  MpcScenario(std::uint64_t seed, int horizon, SwingForces swing = SwingForces::Bounds);

  int horizon() const { return horizon_; }
  int num_variables() const { return 24 * horizon_; }
  int num_constraints() const { return 20 * horizon_; }
  static constexpr int kVariablesPerStep = 24;
  static constexpr int kRowsPerStep = 20;
  // Foot `foot` in stance at absolute step `step` (a trot with four-foot stance phases).
  static bool in_stance(int step, int foot);
  // The QP of tick `tick` (the horizon covers absolute steps tick .. tick + horizon - 1).
  void problem_at(int tick, Problem& out) const;

 private:
  int horizon_;
  SwingForces swing_;
  double dt_ = 0.01;
  double mass_ = 9.0;
  MatX joint_to_base_;  // 3 x 12: base angular rate per joint velocity (transformed CMM part)
  Mat3 inertia_inverse_;
  std::uint64_t seed_;
};

}  // namespace mato::qp::testing
