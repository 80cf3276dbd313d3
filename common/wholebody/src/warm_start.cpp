#include "mato/wholebody/warm_start.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>

#include <ceres/ceres.h>
#include <ceres/jet.h>

#include "mato/core/error.hpp"
#include "mato/model/autodiff.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/motion/legs.hpp"

namespace mato::wholebody {

namespace {

constexpr int kNumConfig = 7 + kNumJoints;
using Jet = ceres::Jet<double, kNumConfig>;  // one knot's parameters: 3 + 4 + 12

// Per-knot targets of the fit.
struct FitTarget {
  Vec3 com = Vec3::Zero();
  Quat orientation = Quat::Identity();
  motion::LegVectors feet = motion::LegVectors::Zero();
  motion::ContactSet feet_weighted{true, true, true, true};
  double com_scale = 0.0, orientation_scale = 0.0, feet_scale = 0.0, posture_scale = 0.0;
};

// The robot in double and in Jets, shared by every residual of one fit.
struct FitModel {
  const model::Model* model = nullptr;
  std::unique_ptr<model::ModelTpl<Jet>> jet;
  std::array<model::FrameIndex, kNumLegs> feet{};
  VecX posture;  // joints (nj)

  template <typename T> const model::ModelTpl<T>& get() const {
    if constexpr (std::is_same_v<T, double>) {
      return *model;
    } else {
      static_assert(std::is_same_v<T, Jet>, "the fit's residuals are differentiated in one block");
      return *jet;
    }
  }
};

// 2 vec(a^* b) with the sign of the short way round: the rotation vector from a to b for small
// angles (the quaternion of the error is taken on the near hemisphere).
template <typename T> void rotation_error(const QuatT<T>& a, const QuatT<T>& b, T* out) {
  const QuatT<T> e = a.conjugate() * b;
  const T sign = e.w() < T(0) ? T(-1) : T(1);
  out[0] = T(2) * sign * e.x();
  out[1] = T(2) * sign * e.y();
  out[2] = T(2) * sign * e.z();
}

// Kinematics workspaces of one residual block, built once (a Data is costly to build in Jets).
// Ceres evaluates a block on one thread at a time; the lock makes that a guarantee.
struct KnotWorkspace {
  explicit KnotWorkspace(const FitModel& fit) : plain(*fit.model, 0), jet(*fit.jet, 0) {}
  model::DataTpl<double> plain;
  model::DataTpl<Jet> jet;
  std::mutex lock;
  template <typename T> model::DataTpl<T>& get() {
    if constexpr (std::is_same_v<T, double>) {
      return plain;
    } else {
      return jet;
    }
  }
};

// CoM, orientation, feet and posture of one knot: 3 + 3 + 12 + 12 residuals.
struct KnotResidual {
  static constexpr int kSize = 30;
  const FitModel* fit;
  FitTarget target;
  std::unique_ptr<KnotWorkspace> work;

  KnotResidual(const FitModel* f, FitTarget t)
      : fit(f), target(std::move(t)), work(std::make_unique<KnotWorkspace>(*f)) {}

  template <typename T>
  bool operator()(const T* position, const T* quaternion, const T* joints, T* r) const {
    const model::ModelTpl<T>& m = fit->template get<T>();
    VecXT<T> q(kNumConfig);
    for (int i = 0; i < 3; ++i) q[i] = position[i];
    for (int i = 0; i < 4; ++i) q[3 + i] = quaternion[i];
    for (int i = 0; i < kNumJoints; ++i) q[7 + i] = joints[i];
    std::lock_guard guard(work->lock);
    model::DataTpl<T>& data = work->template get<T>();
    const Vec3T<T> com = model::center_of_mass(m, data, q);  // runs the kinematics
    for (int i = 0; i < 3; ++i) r[i] = T(target.com_scale) * (com[i] - T(target.com[i]));
    const QuatT<T> rotation(quaternion[3], quaternion[0], quaternion[1], quaternion[2]);
    rotation_error(target.orientation.template cast<T>(), rotation, r + 3);
    for (int i = 3; i < 6; ++i) r[i] *= T(target.orientation_scale);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto& frame = m.frames[static_cast<std::size_t>(fit->feet[leg])];
      const Vec3T<T> p = data.oMi[frame.body].act(frame.placement.translation);
      const double scale = target.feet_weighted[leg] ? target.feet_scale : 0.0;
      for (int i = 0; i < 3; ++i) r[6 + 3 * leg + i] = T(scale) * (p[i] - T(target.feet(i, leg)));
    }
    for (int j = 0; j < kNumJoints; ++j) {
      r[18 + j] = T(target.posture_scale) * (joints[j] - T(fit->posture[j]));
    }
    return true;
  }
};

// Change of the configuration between neighbouring knots (3 + 3 + 12).
struct SmoothResidual {
  double scale;
  template <typename T>
  bool operator()(const T* p0, const T* q0, const T* j0, const T* p1, const T* q1, const T* j1,
                  T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = T(scale) * (p1[i] - p0[i]);
    rotation_error(QuatT<T>(q0[3], q0[0], q0[1], q0[2]), QuatT<T>(q1[3], q1[0], q1[1], q1[2]),
                   r + 3);
    for (int i = 3; i < 6; ++i) r[i] *= T(scale);
    for (int j = 0; j < kNumJoints; ++j) r[6 + j] = T(scale) * (j1[j] - j0[j]);
    return true;
  }
};

struct KnotBlocks {
  double position[3];
  double quaternion[4];  // x y z w (Eigen's order, as in q)
  double joints[kNumJoints];
};

void to_blocks(const VecX& q, KnotBlocks& b) {
  for (int i = 0; i < 3; ++i) b.position[i] = q[i];
  for (int i = 0; i < 4; ++i) b.quaternion[i] = q[3 + i];
  for (int i = 0; i < kNumJoints; ++i) b.joints[i] = q[7 + i];
}

VecX from_blocks(const KnotBlocks& b) {
  VecX q(kNumConfig);
  for (int i = 0; i < 3; ++i) q[i] = b.position[i];
  for (int i = 0; i < 4; ++i) q[3 + i] = b.quaternion[i];
  for (int i = 0; i < kNumJoints; ++i) q[7 + i] = b.joints[i];
  q.segment<4>(3).normalize();
  return q;
}

void configure_solver(ceres::Solver::Options& o, int max_iterations, double tolerance,
                      int threads) {
  o.max_num_iterations = max_iterations;
  o.function_tolerance = tolerance;
  o.num_threads = std::max(1, threads);
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    o.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  } else {
    o.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  }
}

void add_knot(ceres::Problem& problem, const FitModel& fit, const FitTarget& target, KnotBlocks& b,
              const model::Model& m) {
  auto* cost = new ceres::AutoDiffCostFunction<KnotResidual, KnotResidual::kSize, 3, 4, kNumJoints>(
      new KnotResidual(&fit, target));
  problem.AddResidualBlock(cost, nullptr, b.position, b.quaternion, b.joints);
  problem.SetManifold(b.quaternion, new ceres::EigenQuaternionManifold);
  for (int j = 0; j < kNumJoints; ++j) {
    problem.SetParameterLowerBound(b.joints, j, m.lower_position_limit[7 + j]);
    problem.SetParameterUpperBound(b.joints, j, m.upper_position_limit[7 + j]);
  }
}

FitModel make_fit_model(const model::Model& m, const std::array<model::FrameIndex, kNumLegs>& feet,
                        const VecX& standing) {
  FitModel fit;
  fit.model = &m;
  fit.jet = std::make_unique<model::ModelTpl<Jet>>(m.template cast<Jet>());
  fit.feet = feet;
  fit.posture = standing.tail(kNumJoints);
  return fit;
}

// Joint-space torques that hold q at rest with the given contact forces.
VecX holding_torques(const model::Model& m, model::Data& data, const VecX& q, const VecX& v,
                     const VecX& a, const std::array<model::FrameIndex, kNumLegs>& feet,
                     const motion::LegVectors& forces, const motion::ContactSet& contacts) {
  std::vector<model::PointForce> f;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (contacts[static_cast<std::size_t>(leg)]) f.push_back({feet[leg], forces.col(leg)});
  }
  return model::rnea(m, data, q, v, a, f).tail(m.nv - 6);
}

// Joint rates that keep the feet in contact at t = 0 at rest while the base moves with
// base_velocity (world linear, world angular): J_c,joints qd = -J_c,base v_base over the stance
// feet, least norm, so legs in swing get zero rates. Zero rates would make every stance foot
// slide with the base, which no contact step can undo (the contact holds accelerations, not
// velocities): the canter's first whole-body knots then carried defects of 20-30.
VecX stance_joint_rates(const model::Model& m, const std::array<model::FrameIndex, kNumLegs>& feet,
                        const VecX& q, const Vec6& base_velocity,
                        const motion::ContactSet& contacts) {
  const int stance = motion::count(contacts);
  if (stance == 0 || base_velocity.isZero(0.0)) return VecX::Zero(kNumJoints);
  model::Data data(m);
  model::forward_kinematics(m, data, q);
  MatX J = MatX::Zero(3 * stance, m.nv);
  int row = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contacts[static_cast<std::size_t>(leg)]) continue;
    model::frame_point_jacobian(m, data, feet[static_cast<std::size_t>(leg)], J.middleRows(row, 3));
    row += 3;
  }
  const VecX rhs = -J.leftCols<6>() * base_velocity;
  const VecX rates = J.rightCols(kNumJoints).completeOrthogonalDecomposition().solve(rhs);
  // A stance leg at (or near) a singular pose cannot hold its foot under that base velocity.
  const double slip = (J.rightCols(kNumJoints) * rates - rhs).norm();
  ensure(slip <= 1e-6 * (1.0 + rhs.norm()),
         "initial state: a stance foot would slide at {:.3g} m/s under the "
         "initial base velocity (a leg at a singular pose)",
         slip);
  for (int j = 0; j < kNumJoints; ++j)
    ensure(
        std::abs(rates[j]) <= m.velocity_limit[6 + j],
        "initial state: holding the {} foot still under the "
        "initial base velocity needs {:.3g} rad/s at joint {} of that leg, beyond its limit {:.3g} rad/s (a leg "
        "near a singular pose)",
        motion::leg_name(j / 3), rates[j], j % 3, m.velocity_limit[6 + j]);
  return rates;
}

}  // namespace

VecX initial_state(const model::Robot& robot, const motion::MotionSpec& spec) {
  const model::Model& m = robot.model;
  ensure(m.nv - 6 == kNumJoints, "initial_state: robot '{}' has {} joints, expected {}", m.name,
         m.nv - 6, kNumJoints);
  ensure(spec.initial.position && spec.initial.rpy,
         "motion '{}': the initial pose needs a position and an rpy", spec.name);
  VecX q = model::neutral(m);
  q.head<3>() = *spec.initial.position;
  q.segment<4>(3) = motion::quaternion_from_rpy(*spec.initial.rpy).coeffs();
  for (int j = 0; j < kNumJoints; ++j) q[7 + j] = robot.config.standing_joints[j];
  if (spec.initial.joints) {
    q.tail(kNumJoints) = *spec.initial.joints;
  } else if (spec.initial.feet) {
    // Fit the joints to the footholds with the base fixed.
    VecX standing = q;
    const FitModel fit = make_fit_model(m, robot.foot_frames, standing);
    FitTarget target;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 hold = spec.initial.feet->col(leg);
      // The foothold is the sphere's contact point: its centre is one radius along the terrain
      // normal (up where nothing is underneath, as in the zero-g motions). The foothold's own
      // height is kept, so a foot that starts in swing (the canter's FR and FL) starts in the
      // air, where CEN's first knot has it.
      const Vec3 normal = spec.terrain.supported(hold.x(), hold.y())
                              ? spec.terrain.normal(hold.x(), hold.y())
                              : Vec3(Vec3::UnitZ());
      target.feet.col(leg) = hold + robot.config.foot_radius * normal;
    }
    target.feet_scale = 100.0;
    target.posture_scale = 1e-3;
    KnotBlocks b;
    to_blocks(q, b);
    ceres::Problem problem;
    add_knot(problem, fit, target, b, m);
    problem.SetParameterBlockConstant(b.position);
    problem.SetParameterBlockConstant(b.quaternion);
    ceres::Solver::Options options;
    configure_solver(options, 100, 1e-14, 1);
    options.linear_solver_type = ceres::DENSE_QR;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    q = from_blocks(b);
    ensure(
        summary.final_cost < 0.5 * 1e4 * 1e-6,
        "motion '{}': the initial footholds are out of reach of the legs (fit residual {:.3g} m)",
        spec.name, std::sqrt(2.0 * summary.final_cost) / 100.0);
  }
  VecX x = VecX::Zero(m.nq + m.nv);
  x.head(m.nq) = q;
  if (spec.initial.linear_velocity) x.segment<3>(m.nq) = *spec.initial.linear_velocity;
  if (spec.initial.angular_velocity) x.segment<3>(m.nq + 3) = *spec.initial.angular_velocity;
  x.tail(kNumJoints) =
      stance_joint_rates(m, robot.foot_frames, q, x.segment<6>(m.nq), spec.contacts_at_knot(0));
  return x;
}

ocp::InitialGuess standing_guess(const WholeBodyProblem& wbp) {
  const ocp::ShootingProblem& problem = wbp.problem();
  const model::Model& m = wbp.model();
  const VecX& x0 = problem.x0();
  const VecX q0 = x0.head(m.nq);
  model::Data data(m);
  const motion::ContactSet contacts = wbp.spec().contacts_at_knot(0);
  const int n = std::max(1, motion::count(contacts));
  const double mass = model::total_mass(m);
  motion::LegVectors forces = motion::LegVectors::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (contacts[static_cast<std::size_t>(leg)]) forces.col(leg) = -mass * m.gravity / n;
  }
  const VecX zero = VecX::Zero(m.nv);
  const VecX tau = holding_torques(m, data, q0, zero, zero, wbp.foot_frames(), forces, contacts);
  ocp::InitialGuess guess;
  guess.xs = problem.constant_states();
  for (int t = 0; t < problem.horizon(); ++t) {
    guess.us.push_back(problem.running(t).nu() > 0 ? tau : VecX());
  }
  return guess;
}

ocp::InitialGuess warm_start(const WholeBodyProblem& wbp, const WarmStartOptions& options,
                             WarmStartReport* report) {
  const auto start = std::chrono::steady_clock::now();
  const ocp::ShootingProblem& problem = wbp.problem();
  const model::Model& m = wbp.model();
  const CentroidalReference& ref = wbp.reference();
  const motion::MotionSpec& spec = wbp.spec();
  const int n = wbp.knot_count();
  const double dt = spec.options.time_step;
  const VecX q0 = problem.x0().head(m.nq);

  // Start every knot from the stand, placed so its CoM and orientation match the reference.
  model::Data data(m);
  const VecX& standing = wbp.standing_configuration();
  const Vec3 com_offset =
      model::center_of_mass(m, data, standing) - standing.head<3>();  // in the level base frame
  std::vector<KnotBlocks> blocks(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const CentroidalKnot& r = ref.knots[static_cast<std::size_t>(k)];
    VecX q = standing;
    q.segment<4>(3) = r.orientation.coeffs();
    q.head<3>() = r.com - r.orientation * com_offset;
    to_blocks(k == 0 ? q0 : q, blocks[static_cast<std::size_t>(k)]);
  }

  const FitModel fit = make_fit_model(m, wbp.foot_frames(), standing);
  ceres::Problem fit_problem;
  for (int k = 0; k < n; ++k) {
    const CentroidalKnot& r = ref.knots[static_cast<std::size_t>(k)];
    FitTarget target;
    target.com = r.com;
    target.orientation = r.orientation;
    target.feet = r.feet;
    target.com_scale = options.com;
    target.orientation_scale = options.orientation;
    target.feet_scale = options.feet;
    target.posture_scale = options.posture;
    add_knot(fit_problem, fit, target, blocks[static_cast<std::size_t>(k)], m);
    if (k > 0) {
      KnotBlocks& a = blocks[static_cast<std::size_t>(k - 1)];
      KnotBlocks& b = blocks[static_cast<std::size_t>(k)];
      auto* smooth =
          new ceres::AutoDiffCostFunction<SmoothResidual, 6 + kNumJoints, 3, 4, kNumJoints, 3, 4,
                                          kNumJoints>(new SmoothResidual{options.smoothness});
      fit_problem.AddResidualBlock(smooth, nullptr, a.position, a.quaternion, a.joints, b.position,
                                   b.quaternion, b.joints);
    }
  }
  // The first knot is the initial state.
  fit_problem.SetParameterBlockConstant(blocks[0].position);
  fit_problem.SetParameterBlockConstant(blocks[0].quaternion);
  fit_problem.SetParameterBlockConstant(blocks[0].joints);

  ceres::Solver::Options solver_options;
  configure_solver(solver_options, options.max_iterations, options.function_tolerance,
                   options.threads);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &fit_problem, &summary);

  std::vector<VecX> qs(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) qs[k] = from_blocks(blocks[static_cast<std::size_t>(k)]);

  // Velocities by differentiation on the manifold; impulses at touchdowns.
  ocp::InitialGuess guess;
  guess.xs.assign(static_cast<std::size_t>(problem.horizon() + 1), problem.x0());
  guess.us.assign(static_cast<std::size_t>(problem.horizon()), VecX());
  std::vector<VecX> v_after(static_cast<std::size_t>(n));   // velocity leaving knot k
  std::vector<VecX> v_before(static_cast<std::size_t>(n));  // velocity arriving at knot k
  v_before[0] = problem.x0().tail(m.nv);
  v_after[0] = v_before[0];
  for (int k = 1; k < n; ++k) {
    v_before[k] = model::difference(m, qs[k - 1], qs[k]) / dt;
    v_after[k] = v_before[k];
    if (const auto node = wbp.impulse_node(k)) {
      const auto& impulse = static_cast<const ImpulseActionModel&>(problem.running(*node));
      v_after[k] = model::impulse_dynamics(m, data, qs[k], v_before[k], impulse.contacts().frames,
                                           0.0, wbp.settings().contact.regularization);
      VecX x(m.nq + m.nv);
      x << qs[k], v_before[k];
      guess.xs[static_cast<std::size_t>(*node)] = x;
    }
    VecX x(m.nq + m.nv);
    x << qs[k], v_after[k];
    guess.xs[static_cast<std::size_t>(wbp.state_index(k))] = x;
  }
  // Torques by inverse dynamics with the reference forces.
  for (int k = 0; k + 1 < n; ++k) {
    const CentroidalKnot& r = ref.knots[static_cast<std::size_t>(k)];
    const VecX a = (v_before[k + 1] - v_after[k]) / dt;
    guess.us[static_cast<std::size_t>(*wbp.step_node(k))] =
        holding_torques(m, data, qs[k], v_after[k], a, wbp.foot_frames(), r.forces, r.contacts);
  }

  if (report) {
    report->iterations = static_cast<int>(summary.iterations.size());
    report->initial_cost = summary.initial_cost;
    report->final_cost = summary.final_cost;
    report->converged = summary.termination_type == ceres::CONVERGENCE;
    report->message = summary.message;
    report->max_com_error = 0.0;
    report->max_feet_error = 0.0;
    for (int k = 0; k < n; ++k) {
      const CentroidalKnot& r = ref.knots[static_cast<std::size_t>(k)];
      report->max_com_error =
          std::max(report->max_com_error, (model::center_of_mass(m, data, qs[k]) - r.com).norm());
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!r.contacts[static_cast<std::size_t>(leg)]) continue;
        const Vec3 p = model::frame_placement(m, data, wbp.foot_frames()[leg]).translation;
        report->max_feet_error = std::max(report->max_feet_error, (p - r.feet.col(leg)).norm());
      }
    }
    report->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return guess;
}

}  // namespace mato::wholebody
