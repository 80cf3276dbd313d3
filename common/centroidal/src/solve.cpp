#include "mato/centroidal/solve.hpp"

#include <chrono>
#include <ctime>
#include <fstream>
#include <limits>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "diagnosis.hpp"
#include "ipopt_adapter.hpp"
#include "mato/centroidal/initial_guess.hpp"
#include "mato/centroidal/nlp.hpp"
#include "mato/centroidal/ordering.hpp"
#include "mato/core/error.hpp"
#include "scotch_random.hpp"

namespace mato::centroidal {
namespace {

struct Outcome {
  SolveStatus status;
  std::string what;
};

Outcome outcome_of(Ipopt::ApplicationReturnStatus status, bool wall_time_exceeded, bool cancelled,
                   const SolverSettings& s) {
  using A = Ipopt::ApplicationReturnStatus;
  switch (status) {
    case A::Solve_Succeeded: return {SolveStatus::Success, "solved"};
    case A::Solved_To_Acceptable_Level:
      return {SolveStatus::Acceptable, "solved to the acceptable tolerance"};
    case A::Infeasible_Problem_Detected:
      return {SolveStatus::Infeasible, "Ipopt converged to a point of local infeasibility"};
    case A::Not_Enough_Degrees_Of_Freedom:
      return {SolveStatus::Infeasible,
              "the spec fixes more than the problem has degrees of freedom"};
    case A::Maximum_Iterations_Exceeded:
      return {SolveStatus::IterationLimit,
              fmt::format("no solution within {} iterations", s.max_iterations)};
    case A::Maximum_CpuTime_Exceeded:
      return {SolveStatus::TimeLimit,
              fmt::format("no solution within {} s of CPU time", s.max_cpu_time)};
    case A::User_Requested_Stop:
      if (cancelled && !wall_time_exceeded) return {SolveStatus::Cancelled, "cancelled"};
      return {SolveStatus::TimeLimit,
              wall_time_exceeded
                  ? fmt::format("no solution within {} s of wall-clock time", s.max_wall_time)
                  : "stopped on request"};
    case A::Search_Direction_Becomes_Too_Small:
    case A::Diverging_Iterates:
    case A::Restoration_Failed:
    case A::Error_In_Step_Computation:
    case A::Invalid_Number_Detected:
    case A::Feasible_Point_Found:
      return {SolveStatus::NumericalFailure, "Ipopt stopped on a numerical failure"};
    default: return {SolveStatus::InvalidProblem, "Ipopt refused the problem"};
  }
}

const char* ipopt_name(Ipopt::ApplicationReturnStatus status) {
  using A = Ipopt::ApplicationReturnStatus;
  switch (status) {
    case A::Solve_Succeeded: return "Solve_Succeeded";
    case A::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case A::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case A::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case A::Diverging_Iterates: return "Diverging_Iterates";
    case A::User_Requested_Stop: return "User_Requested_Stop";
    case A::Feasible_Point_Found: return "Feasible_Point_Found";
    case A::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case A::Restoration_Failed: return "Restoration_Failed";
    case A::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case A::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case A::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case A::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case A::Invalid_Option: return "Invalid_Option";
    case A::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case A::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case A::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case A::Insufficient_Memory: return "Insufficient_Memory";
    case A::Internal_Error: return "Internal_Error";
  }
  return "unknown";
}

// MUMPS's ICNTL(7) codes (1, an ordering given by the caller, is not offered by Ipopt).
int mumps_pivot_order(SolverSettings::Ordering ordering) {
  using O = SolverSettings::Ordering;
  switch (ordering) {
    case O::Amd: return 0;
    case O::Amf: return 2;
    case O::Scotch: return 3;
    case O::Pord: return 4;
    case O::Metis: return 5;
    case O::Qamd: return 6;
    case O::Automatic: return 7;
  }
  return 7;
}

const char* ordering_name(SolverSettings::Ordering ordering) {
  using O = SolverSettings::Ordering;
  switch (ordering) {
    case O::Amd: return "amd";
    case O::Amf: return "amf";
    case O::Scotch: return "scotch";
    case O::Pord: return "pord";
    case O::Metis: return "metis";
    case O::Qamd: return "qamd";
    case O::Automatic: return "automatic";
  }
  return "automatic";
}

// SCOTCH on several threads orders differently from run to run (ordering.hpp): the
// deterministic AMF then, so that a request still gives the same plan every time.
SolverSettings::Ordering reproducible_ordering(SolverSettings::Ordering requested) {
  if (requested != SolverSettings::Ordering::Scotch || scotch_runs_on_one_thread())
    return requested;
  spdlog::warn(
      "centroidal: SCOTCH_PTHREAD_NUMBER is not 1 in this process, so MUMPS orders with AMF "
      "instead of SCOTCH (reproducible, slower); call run_scotch_on_one_thread() in main");
  return SolverSettings::Ordering::Amf;
}

void set_options(Ipopt::OptionsList& o, const SolverSettings& s, SolverSettings::Ordering ordering,
                 bool warm) {
  o.SetStringValue("sb", "yes");  // no banner
  o.SetIntegerValue("print_level", s.print_level);
  if (!s.output_file.empty()) {
    o.SetStringValue("output_file", s.output_file);
    o.SetIntegerValue("file_print_level", 5);
  }
  o.SetStringValue("linear_solver", "mumps");
  // The variables and rows are scaled already (get_scaling_parameters); MUMPS's own scaling
  // only costs time here.
  o.SetIntegerValue("mumps_scaling", 0);
  o.SetIntegerValue("mumps_permuting_scaling", 0);
  // Ipopt's default (1000) reserves eleven times MUMPS's workspace estimate, and allocating and
  // touching that at every factorisation took a third (twisting jump) to a half (parkour) of the
  // CPU time. 100 % extra is plenty; if MUMPS ever runs short, Ipopt raises it and refactorises.
  o.SetIntegerValue("mumps_mem_percent", 100);
  o.SetIntegerValue("mumps_pivot_order", mumps_pivot_order(ordering));
  o.SetStringValue("hessian_approximation", "exact");
  o.SetStringValue("nlp_scaling_method", "user-scaling");
  o.SetIntegerValue("max_iter", s.max_iterations);
  o.SetNumericValue("max_cpu_time", s.max_cpu_time);
  o.SetNumericValue("tol", s.tolerance);
  o.SetNumericValue("constr_viol_tol", s.constraint_tolerance);
  o.SetNumericValue("acceptable_tol", s.acceptable_tolerance);
  o.SetNumericValue("acceptable_constr_viol_tol", 1e-6);
  o.SetStringValue("mu_strategy", s.adaptive_barrier ? "adaptive" : "monotone");
  // Ipopt relaxes every bound by this factor of its size (default 1e-8); the normal-force limit
  // is a few hundred newtons, so the default would allow a violation of a few 1e-6 N.
  o.SetNumericValue("bound_relax_factor", 1e-10);
  // The starting point is built to be near feasible: push it less into the interior than the
  // default 1e-2 (about a third fewer iterations on the shipped motions).
  o.SetNumericValue("bound_push", 1e-4);
  o.SetNumericValue("bound_frac", 1e-4);
  if (s.derivative_test != SolverSettings::DerivativeTest::None) {
    o.SetStringValue("derivative_test",
                     s.derivative_test == SolverSettings::DerivativeTest::FirstOrder
                         ? "first-order"
                         : "second-order");
    o.SetNumericValue("derivative_test_tol", 1e-4);
    o.SetNumericValue("derivative_test_perturbation", 1e-7);
    o.SetNumericValue("point_perturbation_radius", 0.0);
  }
  if (warm) {
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("mu_init", s.warm_start_mu);
    o.SetNumericValue("warm_start_bound_push", 1e-6);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
  }
}

bool same_shape(const WarmStart& w, const CentroidalNlp& nlp) {
  return w.x.size() == nlp.num_variables() && w.z_lower.size() == nlp.num_variables() &&
         w.z_upper.size() == nlp.num_variables() && w.lambda.size() == nlp.num_constraints();
}

}  // namespace

CentroidalResult solve(const CentroidalProblem& problem, const CentroidalOptions& requested,
                       const SolveInputs& inputs) {
  const CentroidalOptions options = with_motion_limits(requested, problem.spec.options);
  const CentroidalNlp nlp(problem, options, inputs.reference);
  const bool ellipsoid = nlp.has_ellipsoid();

  // Starting point.
  VecX x0;
  const WarmStart* duals = nullptr;
  if (inputs.warm_start) {
    const WarmStart& w = inputs.warm_start->warm_start;
    if (same_shape(w, nlp)) {
      x0 = w.x.cwiseMax(nlp.variable_lower()).cwiseMin(nlp.variable_upper());
      duals = &w;
    } else {
      x0 = nlp.pack(inputs.warm_start->trajectory);
    }
  } else if (inputs.reference) {
    x0 = nlp.pack(guess_from_reference(problem, *inputs.reference, ellipsoid,
                                       options.constraints.box_half_extent));
  } else {
    x0 = nlp.pack(guess_from_spec(problem, ellipsoid, options.constraints.box_half_extent));
  }

  CentroidalResult result;
  SolverStats& stats = result.stats;
  stats.variables = nlp.num_variables();
  stats.constraints = nlp.num_constraints();
  stats.jacobian_nonzeros = static_cast<int>(nlp.jacobian_rows().size());
  stats.hessian_nonzeros = static_cast<int>(nlp.hessian_rows().size());
  stats.warm_started = duals != nullptr;

  if (!nlp.contradictions().empty()) {
    const auto& c = nlp.contradictions();
    stats.status = SolveStatus::Infeasible;
    stats.ipopt_message = "not run";
    stats.reason =
        fmt::format("the spec contradicts itself: {}{}; likely cause: {}", c.front(),
                    c.size() > 1 ? fmt::format(" (and {} more)", c.size() - 1) : "",
                    "poses, footholds or velocities that no motion can satisfy together");
    stats.constraint_violation = nlp.max_violation(x0.data());
    stats.objective = nlp.objective(x0.data());
    result.trajectory = nlp.unpack(x0.data());
    return result;
  }

  if (!nlp.constraints(x0.data(), VecX(nlp.num_constraints()).data())) {
    stats.status = SolveStatus::Infeasible;
    stats.ipopt_message = "not run";
    stats.reason =
        detail::explain_failure(nlp, x0.data(), "the starting point cannot be evaluated", options);
    stats.constraint_violation = std::numeric_limits<double>::infinity();
    stats.objective = nlp.objective(x0.data());
    result.trajectory = nlp.unpack(x0.data());
    return result;
  }

  ensure(options.solver.options_file.empty() || std::ifstream(options.solver.options_file).good(),
         "centroidal solver: the Ipopt options file '{}' cannot be read",
         options.solver.options_file);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  const SolverSettings::Ordering ordering = reproducible_ordering(options.solver.ordering);
  stats.ordering = ordering_name(ordering);
  set_options(*app->Options(), options.solver, ordering, duals != nullptr);
  Ipopt::SmartPtr<detail::IpoptAdapter> adapter = new detail::IpoptAdapter(
      nlp, x0, duals, options.solver.max_wall_time, options.solver.keep_going);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  // MUMPS orders the KKT matrix once per solve, at its first factorisation.
  if (ordering == SolverSettings::Ordering::Scotch) detail::reset_scotch_random_state();
  Ipopt::ApplicationReturnStatus status = app->Initialize(options.solver.options_file);
  if (status == Ipopt::Solve_Succeeded)
    status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(adapter));
  stats.solve_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.cpu_time = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  const Outcome outcome =
      outcome_of(status, adapter->wall_time_exceeded, adapter->cancelled, options.solver);
  stats.status = outcome.status;
  stats.ipopt_status = static_cast<int>(status);
  stats.ipopt_message = ipopt_name(status);
  stats.iterations =
      IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : adapter->iterations;
  const VecX& x = adapter->point.x;
  stats.constraint_violation = nlp.max_violation(x.data());
  stats.objective = nlp.objective(x.data());
  if (result.success()) {
    stats.reason =
        fmt::format("{} in {} iterations ({:.3f} s), constraint violation {:.2g}", outcome.what,
                    stats.iterations, stats.solve_time, stats.constraint_violation);
  } else {
    stats.reason =
        detail::explain_failure(nlp, x.data(),
                                fmt::format("{} (Ipopt: {} after {} iterations)", outcome.what,
                                            stats.ipopt_message, stats.iterations),
                                options);
  }
  result.trajectory = nlp.unpack(x.data());
  result.warm_start = adapter->point;
  spdlog::debug(
      "centroidal: {} after {} Ipopt iterations ({:.3f} s{}): objective {:.17g}, "
      "constraint violation {:.3g}",
      stats.ipopt_message, stats.iterations, stats.solve_time, stats.warm_started ? ", warm" : "",
      stats.objective, stats.constraint_violation);
  return result;
}

}  // namespace mato::centroidal
