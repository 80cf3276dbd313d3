#pragma once
// How to set up and solve the centroidal optimisation (Formulation 1). Defaults are the ones the
// shipped motions are tuned and tested with (docs/centroidal.md).
#include <functional>
#include <optional>
#include <string>

#include "mato/core/types.hpp"
#include "mato/motion/motion_spec.hpp"

namespace mato::centroidal {

// L_cen: the user heuristics. Every term is an integral over the horizon (sum over knots or
// intervals times the time step), so weights do not depend on the knot count.
struct HeuristicWeights {
  // int |dp_j/dt|^2 dt over all feet. 0.1 rather than 1: with 1 the swing feet could not follow
  // the WBD's feet between iterations (docs/consensus.md, Table I).
  double foot_velocity = 0.1;
  double force_rate = 2e-6;             // int |df_j/dt|^2 dt: force smoothness
  double force = 1e-4;                  // int |f_j|^2 dt: spreads the load over the stance feet
  double angular_rate = 1e-3;           // int |dtheta/dt|^2 dt
  double angular_momentum_rate = 1e-3;  // int |dl/dt|^2 dt
  double ellipsoid_rate = 1e-1;         // int |de/dt|^2 + |dgamma/dt|^2 dt (ellipsoid on)
};

// Psi_cen: tracking of a whole-body reference (diagonals of the paper's Q matrices, per knot,
// times the time step). Used only when a reference is given.
struct TrackingWeights {
  Vec3 com = Vec3::Constant(1e3);                // Q_r on r - r_ref
  Vec3 linear_momentum = Vec3::Constant(1.0);    // Q_k on m dr/dt - k_ref
  Vec3 angular_momentum = Vec3::Constant(10.0);  // Q_l on l - l_ref
  Vec3 feet = Vec3::Constant(1e4);  // Q_p on p_j - p_j,ref (1e3 left EE residuals 2-4x larger)
  double inertia = 1e5;             // Q_I on |I_ellip - I_crb|_F^2 (ellipsoid on)
};

// Constraints whose numbers the paper leaves to the user.
struct ConstraintSettings {
  // (3l): each foot stays in a box of these half-extents (base frame) around its nominal
  // foothold, the foothold of the standing robot relative to its CoM.
  Vec3 box_half_extent = Vec3(0.15, 0.10, 0.10);  // m
  // Upper bound on each foot's normal force, as a multiple of the robot's weight m * 9.81 (also
  // used in zero gravity). Not in the paper: without it any jump is feasible with enough force.
  double max_normal_force_factor = 2.0;
  // Bounds on the ellipsoid semi-axes (ellipsoid on), m.
  double min_semi_axis = 0.01;
  double max_semi_axis = 1.0;
};

struct SolverSettings {
  int max_iterations = 500;
  double max_cpu_time = 60.0;    // s, Ipopt's own limit
  double max_wall_time = 120.0;  // s, checked after every iteration
  // Asked after every Ipopt iteration: false stops the solve (status Cancelled). Empty: never
  // asked. A plan's cancel flag reaches a running CEN solve this way.
  std::function<bool()> keep_going;
  double tolerance = 1e-6;             // Ipopt tol (scaled KKT error)
  double constraint_tolerance = 1e-8;  // Ipopt constr_viol_tol (absolute, max norm)
  double acceptable_tolerance = 1e-4;  // Ipopt acceptable_tol
  int print_level = 0;                 // Ipopt print_level (0 = silent)
  std::string output_file;             // Ipopt log file ("" = none), written at file_print_level 5
  // An Ipopt options file read on top of these settings, for experiments ("" = none). Ipopt's
  // own default would read ./ipopt.opt from whatever directory a service runs in.
  std::string options_file;
  bool adaptive_barrier = true;  // mu_strategy adaptive (else monotone)
  // Ipopt's derivative checker before iterating, at the starting point itself (no random
  // perturbation of it), with forward differences of step 1e-7 (relative); results in the log.
  enum class DerivativeTest { None, FirstOrder, SecondOrder };
  DerivativeTest derivative_test = DerivativeTest::None;
  // Barrier parameter to restart from when warm-starting from a previous solution. Ipopt reads
  // it only with the monotone strategy; the adaptive one chooses its own, so under it the warm
  // solves take the same iterations for any value from 1e-3 to 1e-8.
  double warm_start_mu = 1e-4;
  // MUMPS's fill-reducing ordering of the KKT matrix (Ipopt's mumps_pivot_order). SCOTCH's
  // nested dissection gives the cheapest factorisations (CEN time 25-45 % below AMF's on the
  // Table I motions, the same Ipopt iterations, docs/RESULTS.md) and is reproducible as solve()
  // runs it: the generator reset before each solve, on one thread (ordering.hpp; without
  // SCOTCH_PTHREAD_NUMBER=1 solve() takes AMF instead). AMF and PORD are deterministic by
  // themselves; METIS is Debian's SCOTCH emulation, randomised like SCOTCH but not reset.
  enum class Ordering { Automatic, Amd, Amf, Scotch, Pord, Metis, Qamd };
  Ordering ordering = Ordering::Scotch;
};

struct CentroidalOptions {
  // Equimomental-ellipsoid variables e, gamma (48 per knot instead of 42). nullopt: the spec's
  // options.ellipsoid.
  std::optional<bool> ellipsoid;
  HeuristicWeights heuristics;
  TrackingWeights tracking;
  ConstraintSettings constraints;
  SolverSettings solver;
};

// `options` with the limits a motion asks for (MotionOptions::kinematic_box,
// max_normal_force) in place of its own: the motion knows what its maneuver needs.
CentroidalOptions with_motion_limits(const CentroidalOptions& options,
                                     const motion::MotionOptions& motion);

}  // namespace mato::centroidal
