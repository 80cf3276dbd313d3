#pragma once
// Formulation 1 transcribed by direct collocation into a sparse NLP, independent of the solver:
// variables, bounds, objective, constraints and their exact first and second derivatives with
// the sparsity structure declared once at construction. solve() hands it to Ipopt; the tests
// check its derivatives against finite differences.
//
// Variables, knot-major, per knot k (docs/centroidal.md):
//   r (3), dr/dt (3), theta (3), dtheta/dt (3), l (3), dl/dt (3), p_j (4 x 3), f_j (4 x 3)
//   [, e (3), gamma (3) with the ellipsoid]                           = 42 or 48 per knot.
#include <memory>
#include <string>
#include <vector>

#include "mato/centroidal/options.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/reference.hpp"
#include "mato/centroidal/solution.hpp"

namespace mato::centroidal {

// Which relation l = I omega (3a, third row) uses.
enum class InertiaModel {
  Rigid,      // I = R(theta) I_stand R(theta)^T: constant inertia, before any reference
  Reference,  // I = I_crb of the whole-body reference at the knot (ellipsoid off)
  Ellipsoid,  // I = I_ellip(e, gamma)
};
const char* to_string(InertiaModel model);

enum class ConstraintKind {
  ComPositionIntegration,      // (3c)
  ComVelocityIntegration,      // (3d) with (3a) row 1
  ThetaIntegration,            // (3e)
  AngularMomentumIntegration,  // (3f)
  AngularMomentumRate,         // (3a) row 2
  AngularMomentumInertia,      // (3a) row 3
  EllipsoidMass,               // (3b)
  NormalForce,                 // (3g) and the normal-force limit
  FrictionPyramid,             // (3h)
  NoSlip,                      // (3j)
  TerrainHeight,               // (3k)
  KinematicRange,              // (3l)
  PositionTarget,              // a base-position target at a knot whose orientation is free
  AngularVelocityTarget,       // an angular-velocity target at a knot whose orientation is free
};
const char* to_string(ConstraintKind kind);

struct ConstraintInfo {
  ConstraintKind kind = ConstraintKind::ComPositionIntegration;
  int knot = 0;       // the knot (the first knot of an interval)
  int leg = -1;       // -1 when not about one foot
  int component = 0;  // x, y, z or the pyramid face
};

// Indices of one knot's variables (-1 where absent).
struct KnotIndices {
  int r = 0, r_dot = 0, theta = 0, theta_dot = 0, l = 0, l_dot = 0;
  std::array<int, kNumLegs> p{}, f{};
  int e = -1, gamma = -1;
};

class CentroidalNlp {
 public:
  // `reference` (may be null: the first alternating iteration) must outlive nothing: it is
  // copied into the NLP. Throws mato::Error on a malformed reference.
  CentroidalNlp(const CentroidalProblem& problem, const CentroidalOptions& options,
                const WholeBodyReference* reference = nullptr);
  ~CentroidalNlp();
  CentroidalNlp(CentroidalNlp&&) noexcept;
  CentroidalNlp& operator=(CentroidalNlp&&) noexcept;

  const CentroidalProblem& problem() const;
  InertiaModel inertia_model() const;
  bool has_ellipsoid() const { return inertia_model() == InertiaModel::Ellipsoid; }
  bool has_tracking() const;
  int variables_per_knot() const;
  KnotIndices indices(int knot) const;

  int num_variables() const;
  int num_constraints() const;
  const VecX& variable_lower() const;
  const VecX& variable_upper() const;
  const VecX& constraint_lower() const;
  const VecX& constraint_upper() const;
  // Typical magnitude of each variable (from the robot's mass, leg length and gravity), for
  // the solver's variable scaling.
  const VecX& variable_scale() const;

  // Objective, gradient, constraints. constraints() returns false where they cannot be
  // evaluated (a stance foot over a point the terrain does not support).
  double objective(const double* x) const;
  void objective_gradient(const double* x, double* gradient) const;
  bool constraints(const double* x, double* g) const;

  // Constraint Jacobian (triplets) and lower triangle of the Lagrangian Hessian
  // objective_factor * d2f + sum_i lambda_i d2g_i (triplets, no duplicates).
  const std::vector<int>& jacobian_rows() const;
  const std::vector<int>& jacobian_cols() const;
  void jacobian_values(const double* x, double* values) const;
  const std::vector<int>& hessian_rows() const;
  const std::vector<int>& hessian_cols() const;
  void hessian_values(const double* x, double objective_factor, const double* lambda,
                      double* values) const;

  const ConstraintInfo& constraint_info(int row) const;
  std::string describe_constraint(
      int row) const;  // e.g. "kinematic range, FR, z, knot 31 (t = 0.31 s)"
  std::string describe_variable(int index) const;  // e.g. "f_FR.z, knot 12 (t = 0.12 s)"

  // Rows whose variables are all fixed by the spec and which those values violate: the spec
  // contradicts itself (such rows are not handed to the solver). Empty when consistent.
  const std::vector<std::string>& contradictions() const;

  // Largest violation of constraints and variable bounds at x (+inf where not evaluable).
  double max_violation(const double* x) const;
  // Violation of each constraint row at x (0 when satisfied).
  VecX row_violations(const double* x) const;

  VecX pack(const CentroidalTrajectory& trajectory) const;  // projected onto the bounds
  CentroidalTrajectory unpack(const double* x) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mato::centroidal
