#pragma once
// What a centroidal solve returns: the trajectory on the knot grid, the solver's statistics, and
// the primal-dual point to warm-start the next solve of the same problem from.
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/motion/legs.hpp"

namespace mato::centroidal {

struct CentroidalKnot {
  double time = 0.0;                          // s
  Vec3 com = Vec3::Zero();                    // r, world, m
  Vec3 com_velocity = Vec3::Zero();           // dr/dt, m/s
  Vec3 theta = Vec3::Zero();                  // angular excursion, roll-pitch-yaw, rad
  Vec3 theta_rate = Vec3::Zero();             // dtheta/dt, rad/s
  Vec3 angular_momentum = Vec3::Zero();       // l about the CoM, world axes, kg m^2/s
  Vec3 angular_momentum_rate = Vec3::Zero();  // dl/dt, N m
  motion::LegVectors feet =
      motion::LegVectors::Zero();  // p_j: footholds (contact points), world, m
  motion::LegVectors forces = motion::LegVectors::Zero();  // f_j on the robot, world, N
  Vec3 semi_axes = Vec3::Zero();      // e (ellipsoid on; else the fit of `inertia`), m
  Vec3 ellipsoid_rpy = Vec3::Zero();  // gamma (ellipsoid on; else the fit of `inertia`), rad
  Mat3 inertia = Mat3::Identity();    // the inertia l = I omega used at this knot, world
  motion::ContactSet contacts{};

  Vec3 angular_velocity() const;  // omega = W(theta) dtheta/dt, world
};

struct CentroidalTrajectory {
  std::string robot;
  std::string motion;
  double mass = 0.0;
  bool ellipsoid = false;  // whether e, gamma were decision variables
  std::vector<CentroidalKnot> knots;
};

enum class SolveStatus {
  Success,     // Ipopt converged to the requested tolerances
  Acceptable,  // converged to Ipopt's acceptable tolerances only
  Infeasible,  // Ipopt found (locally) no feasible point, or the spec contradicts itself
  IterationLimit,
  TimeLimit,         // CPU or wall-clock limit
  NumericalFailure,  // restoration failed, step too small, invalid numbers, ...
  InvalidProblem,    // Ipopt refused the problem or an option (a bug, not a spec problem)
  Cancelled,         // SolverSettings::keep_going said stop
};
const char* to_string(SolveStatus status);

struct SolverStats {
  SolveStatus status = SolveStatus::InvalidProblem;
  int ipopt_status = 0;       // Ipopt's ApplicationReturnStatus
  std::string ipopt_message;  // its name, e.g. "Solve_Succeeded"
  std::string reason;         // one sentence for a person: what happened, likely cause
  int iterations = 0;
  double solve_time = 0.0;            // s, wall clock of the Ipopt call
  double cpu_time = 0.0;              // s, process CPU time of the Ipopt call
  double constraint_violation = 0.0;  // max over constraints and bounds, unscaled
  double objective = 0.0;
  int variables = 0;
  int constraints = 0;
  int jacobian_nonzeros = 0;
  int hessian_nonzeros = 0;
  bool warm_started = false;
  std::string ordering;  // MUMPS's fill-reducing ordering of this solve ("scotch", "amf", ...)
};

// The NLP point of a solve (same problem, options and reference layout to be reusable).
struct WarmStart {
  VecX x, z_lower, z_upper, lambda;
  bool empty() const { return x.size() == 0; }
};

struct CentroidalResult {
  CentroidalTrajectory trajectory;
  SolverStats stats;
  WarmStart warm_start;
  bool success() const {
    return stats.status == SolveStatus::Success || stats.status == SolveStatus::Acceptable;
  }
};

}  // namespace mato::centroidal
