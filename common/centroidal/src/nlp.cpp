#include "mato/centroidal/nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <spdlog/fmt/fmt.h>

#include "autodiff_block.hpp"
#include "functors.hpp"
#include "layout.hpp"
#include "linear_blocks.hpp"
#include "mato/centroidal/ellipsoid.hpp"
#include "mato/centroidal/rotation.hpp"
#include "mato/core/error.hpp"

namespace mato::centroidal {

using detail::ConstraintBlock;
using detail::CostBlock;
using detail::LinearRow;
using detail::QuadraticTerm;

const char* to_string(InertiaModel model) {
  switch (model) {
    case InertiaModel::Rigid: return "rigid (constant inertia)";
    case InertiaModel::Reference: return "reference CRB inertia";
    case InertiaModel::Ellipsoid: return "equimomental ellipsoid";
  }
  return "?";
}

const char* to_string(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::ComPositionIntegration: return "CoM position integration (3c)";
    case ConstraintKind::ComVelocityIntegration: return "CoM velocity integration (3d)";
    case ConstraintKind::ThetaIntegration: return "orientation integration (3e)";
    case ConstraintKind::AngularMomentumIntegration: return "angular momentum integration (3f)";
    case ConstraintKind::AngularMomentumRate: return "angular momentum rate (3a)";
    case ConstraintKind::AngularMomentumInertia:
      return "angular momentum = inertia x angular velocity (3a)";
    case ConstraintKind::EllipsoidMass: return "ellipsoid mass (3b)";
    case ConstraintKind::NormalForce: return "normal force (3g)";
    case ConstraintKind::FrictionPyramid: return "friction pyramid (3h)";
    case ConstraintKind::NoSlip: return "no slip (3j)";
    case ConstraintKind::TerrainHeight: return "foot on terrain (3k)";
    case ConstraintKind::KinematicRange: return "kinematic range (3l)";
    case ConstraintKind::PositionTarget: return "base position target";
    case ConstraintKind::AngularVelocityTarget: return "angular velocity target";
  }
  return "?";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kAxis[] = {"x", "y", "z"};

bool is_zero(const Vec3& v) { return v.cwiseAbs().maxCoeff() == 0.0; }

}  // namespace

struct CentroidalNlp::Impl {
  CentroidalProblem problem;
  CentroidalOptions options;
  std::optional<WholeBodyReference> reference;
  InertiaModel model = InertiaModel::Rigid;
  int nvk = detail::kVariablesPerKnot;
  int n = 0;
  double mass = 0.0;
  Mat3 body_offset = Mat3::Identity();  // ellipsoid frame in the base frame (identity without it)
  std::vector<double> density;          // rho per knot (ellipsoid)

  VecX x_lower, x_upper, g_lower_v, g_upper_v, x_scale;
  std::vector<double> g_lower, g_upper;
  std::vector<ConstraintInfo> infos;
  std::vector<std::unique_ptr<ConstraintBlock>> constraints;
  std::vector<std::unique_ptr<CostBlock>> costs;
  detail::SparsityBuilder sparsity;
  std::vector<std::string> contradictions;

  int N() const { return problem.knots; }
  double dt() const { return problem.time_step; }
  int base(int k) const { return k * nvk; }
  int r(int k) const { return base(k) + detail::kOffsetR; }
  int r_dot(int k) const { return base(k) + detail::kOffsetRDot; }
  int theta(int k) const { return base(k) + detail::kOffsetTheta; }
  int theta_dot(int k) const { return base(k) + detail::kOffsetThetaDot; }
  int l(int k) const { return base(k) + detail::kOffsetL; }
  int l_dot(int k) const { return base(k) + detail::kOffsetLDot; }
  int p(int k, int j) const { return base(k) + detail::kOffsetFeet + 3 * j; }
  int f(int k, int j) const { return base(k) + detail::kOffsetForces + 3 * j; }
  int e(int k) const { return base(k) + detail::kOffsetE; }
  int gamma(int k) const { return base(k) + detail::kOffsetGamma; }
  // The angles that orient the trunk: theta, or gamma when the ellipsoid carries the shape.
  int body_angles(int k) const { return model == InertiaModel::Ellipsoid ? gamma(k) : theta(k); }
  bool stance(int k, int j) const { return problem.in_contact(k, j); }

  std::string where(int k) const {
    return fmt::format("knot {} (t = {:.3f} s)", k, problem.time(k));
  }

  void fix(int index, double value) {
    x_lower[index] = value;
    x_upper[index] = value;
  }
  void fix3(int index, const Vec3& value) {
    for (int c = 0; c < 3; ++c) fix(index + c, value[c]);
  }
  bool fixed(int index) const { return x_lower[index] == x_upper[index]; }

  // ---- building ------------------------------------------------------------------------------

  void build() {
    mass = problem.robot.mass;
    nvk = model == InertiaModel::Ellipsoid ? detail::kVariablesPerKnotEllipsoid
                                           : detail::kVariablesPerKnot;
    n = N() * nvk;
    if (model == InertiaModel::Ellipsoid) body_offset = problem.ellipsoid_offset;
    density.assign(static_cast<std::size_t>(N()), problem.initial_ellipsoid.density);
    if (reference && model == InertiaModel::Ellipsoid) {
      for (int k = 0; k < N(); ++k)
        density[static_cast<std::size_t>(k)] =
            density_from_inertia(reference->knots[static_cast<std::size_t>(k)].inertia, mass);
    }
    x_lower = VecX::Constant(n, -kInf);
    x_upper = VecX::Constant(n, kInf);
    set_scales();
    set_bounds();
    add_knot_constraints();
    add_interval_constraints();
    add_costs();
    g_lower_v = Eigen::Map<const VecX>(g_lower.data(), static_cast<Eigen::Index>(g_lower.size()));
    g_upper_v = Eigen::Map<const VecX>(g_upper.data(), static_cast<Eigen::Index>(g_upper.size()));
  }

  // Units of a standing robot: length L = its standing CoM height, time sqrt(L / 9.81), force
  // its weight; every variable is scaled by the unit of its dimension.
  void set_scales() {
    const double length = std::max(0.1, -problem.robot.nominal_feet.row(2).mean());
    const double time = std::sqrt(length / 9.81);
    const double force = mass * 9.81;
    x_scale = VecX::Ones(n);
    for (int k = 0; k < N(); ++k) {
      x_scale.segment<3>(r(k)).setConstant(length);
      x_scale.segment<3>(r_dot(k)).setConstant(length / time);
      x_scale.segment<3>(theta(k)).setConstant(1.0);
      x_scale.segment<3>(theta_dot(k)).setConstant(1.0 / time);
      x_scale.segment<3>(l(k)).setConstant(mass * length * length / time);
      x_scale.segment<3>(l_dot(k)).setConstant(force * length);
      for (int j = 0; j < kNumLegs; ++j) {
        x_scale.segment<3>(p(k, j)).setConstant(length);
        x_scale.segment<3>(f(k, j)).setConstant(force);
      }
      if (model == InertiaModel::Ellipsoid) {
        x_scale.segment<3>(e(k)).setConstant(length);
        x_scale.segment<3>(gamma(k)).setConstant(1.0);
      }
    }
  }

  void set_bounds() {
    for (int k = 0; k < N(); ++k) {
      for (int j = 0; j < kNumLegs; ++j)
        if (!stance(k, j)) fix3(f(k, j), Vec3::Zero());  // (3i)
      if (model == InertiaModel::Ellipsoid) {
        for (int c = 0; c < 3; ++c) {
          x_lower[e(k) + c] = options.constraints.min_semi_axis;
          x_upper[e(k) + c] = options.constraints.max_semi_axis;
        }
      }
    }
    for (const KnotTarget& target : problem.targets) set_target(target);
  }

  void set_target(const KnotTarget& target) {
    const int k = target.knot;
    const motion::Pose& pose = target.pose;
    bool theta_fixed = false;
    if (pose.rpy) {
      if (model == InertiaModel::Ellipsoid) {
        fix3(gamma(k), rpy_from_rotation(rotation_from_rpy(*pose.rpy) * body_offset, *pose.rpy));
        if (k == 0) {
          fix3(theta(0), *pose.rpy);  // the excursion starts at the initial orientation
          theta_fixed = true;
        }
      } else {
        fix3(theta(k), *pose.rpy);
        theta_fixed = true;
      }
    }
    if (k == 0 && model == InertiaModel::Ellipsoid) fix3(e(0), problem.initial_ellipsoid.semi_axes);
    if (pose.position) {
      if (pose.rpy) {
        fix3(r(k), *pose.position + rotation_from_rpy(*pose.rpy) * target.com_offset);
      } else {
        detail::BasePosition functor{body_offset, target.com_offset};
        const int a = body_angles(k), c = r(k);
        add_constraint(std::make_unique<detail::AutoDiffConstraint<detail::BasePosition>>(
                           functor, std::array<int, 6>{a, a + 1, a + 2, c, c + 1, c + 2}),
                       {pose.position->x(), pose.position->y(), pose.position->z()},
                       {pose.position->x(), pose.position->y(), pose.position->z()},
                       ConstraintKind::PositionTarget, k);
      }
    }
    if (pose.linear_velocity) fix3(r_dot(k), *pose.linear_velocity);
    if (pose.angular_velocity) {
      const Vec3& omega = *pose.angular_velocity;
      if (is_zero(omega)) {
        fix3(theta_dot(k), Vec3::Zero());
      } else if (theta_fixed) {
        const Vec3 angles(x_lower[theta(k)], x_lower[theta(k) + 1], x_lower[theta(k) + 2]);
        fix3(theta_dot(k), rpy_rates_from_angular_velocity(angles, omega));
      } else {
        const int a = theta(k), b = theta_dot(k);
        add_constraint(
            std::make_unique<detail::AutoDiffConstraint<detail::AngularVelocity>>(
                detail::AngularVelocity{}, std::array<int, 6>{a, a + 1, a + 2, b, b + 1, b + 2}),
            {omega.x(), omega.y(), omega.z()}, {omega.x(), omega.y(), omega.z()},
            ConstraintKind::AngularVelocityTarget, k);
      }
    }
    if (pose.feet)
      for (int j = 0; j < kNumLegs; ++j) fix3(p(k, j), pose.feet->col(j));
  }

  // Adds a block with per-row bounds, unless every variable it reads is fixed: then it is
  // checked at those values (a violation is a contradiction in the spec) and left out.
  void add_constraint(std::unique_ptr<ConstraintBlock> block, const std::vector<double>& lower,
                      const std::vector<double>& upper, ConstraintKind kind, int knot, int leg = -1,
                      std::vector<ConstraintKind> row_kinds = {}) {
    const int rows = block->rows();
    const std::vector<int> vars = block->variables();
    const bool all_fixed = std::all_of(vars.begin(), vars.end(), [&](int i) { return fixed(i); });
    auto info_of = [&](int row) {
      ConstraintInfo info;
      info.kind = row_kinds.empty() ? kind : row_kinds[static_cast<std::size_t>(row)];
      info.knot = knot;
      info.leg = leg;
      info.component = row_kinds.empty() ? row : (row == 0 ? 0 : row - 1);
      return info;
    };
    if (all_fixed) {
      detail::SparsityBuilder scratch;
      block->declare(0, scratch);
      std::vector<double> g(static_cast<std::size_t>(rows), 0.0);
      const bool ok = block->evaluate(x_lower.data(), g.data());
      for (int row = 0; row < rows; ++row) {
        const auto i = static_cast<std::size_t>(row);
        const double violation = ok ? std::max({lower[i] - g[i], g[i] - upper[i], 0.0}) : kInf;
        if (!ok) {
          contradictions.push_back(fmt::format(
              "{} cannot hold: the spec fixes a stance foot where the terrain gives no support",
              describe(info_of(row))));
          break;
        }
        if (violation > 1e-9)
          contradictions.push_back(
              fmt::format("{} is violated by {:.4g} at the values the spec fixes",
                          describe(info_of(row)), violation));
      }
      return;
    }
    const int first_row = static_cast<int>(g_lower.size());
    block->declare(first_row, sparsity);
    for (int row = 0; row < rows; ++row) {
      g_lower.push_back(lower[static_cast<std::size_t>(row)]);
      g_upper.push_back(upper[static_cast<std::size_t>(row)]);
      infos.push_back(info_of(row));
    }
    constraints.push_back(std::move(block));
  }

  void add_knot_constraints() {
    const double f_max = options.constraints.max_normal_force_factor * mass * 9.81;
    const double mu = problem.spec.options.friction;
    for (int k = 0; k < N(); ++k) {
      // (3a) row 2.
      std::vector<std::pair<int, int>> feet;
      for (int j = 0; j < kNumLegs; ++j)
        if (stance(k, j)) feet.emplace_back(p(k, j), f(k, j));
      add_constraint(std::make_unique<detail::MomentRows>(r(k), l_dot(k), std::move(feet)),
                     {0, 0, 0}, {0, 0, 0}, ConstraintKind::AngularMomentumRate, k);
      add_momentum_relation(k);
      if (model == InertiaModel::Ellipsoid) {
        const int ei = e(k);
        add_constraint(std::make_unique<detail::AutoDiffConstraint<detail::EllipsoidMass>>(
                           detail::EllipsoidMass{density[static_cast<std::size_t>(k)] / mass},
                           std::array<int, 3>{ei, ei + 1, ei + 2}),
                       {0.0}, {0.0}, ConstraintKind::EllipsoidMass, k);
      }
      // (3l).
      const Vec3& half = options.constraints.box_half_extent;
      for (int j = 0; j < kNumLegs; ++j) {
        const Vec3 centre = problem.robot.nominal_feet.col(j);
        const int a = body_angles(k), rc = r(k), pj = p(k, j);
        add_constraint(
            std::make_unique<detail::AutoDiffConstraint<detail::FootInBase>>(
                detail::FootInBase{body_offset, model == InertiaModel::Ellipsoid},
                std::array<int, 9>{a, a + 1, a + 2, rc, rc + 1, rc + 2, pj, pj + 1, pj + 2}),
            {centre.x() - half.x(), centre.y() - half.y(), centre.z() - half.z()},
            {centre.x() + half.x(), centre.y() + half.y(), centre.z() + half.z()},
            ConstraintKind::KinematicRange, k, j);
      }
      // (3g), (3h), (3k) for the stance feet.
      for (int j = 0; j < kNumLegs; ++j) {
        if (!stance(k, j)) continue;
        add_constraint(
            std::make_unique<detail::FrictionRows>(problem.spec.terrain, mu, p(k, j), f(k, j)),
            {0.0, -kInf, -kInf, -kInf, -kInf}, {f_max, 0.0, 0.0, 0.0, 0.0},
            ConstraintKind::NormalForce, k, j,
            {ConstraintKind::NormalForce, ConstraintKind::FrictionPyramid,
             ConstraintKind::FrictionPyramid, ConstraintKind::FrictionPyramid,
             ConstraintKind::FrictionPyramid});
        add_constraint(std::make_unique<detail::TerrainHeightRow>(problem.spec.terrain, p(k, j)),
                       {0.0}, {0.0}, ConstraintKind::TerrainHeight, k, j);
      }
    }
  }

  void add_momentum_relation(int k) {
    const int t = theta(k), td = theta_dot(k), li = l(k);
    const std::vector<double> zero = {0, 0, 0};
    switch (model) {
      case InertiaModel::Rigid:
        add_constraint(
            std::make_unique<detail::AutoDiffConstraint<detail::RigidMomentum>>(
                detail::RigidMomentum{problem.robot.standing_inertia},
                std::array<int, 9>{t, t + 1, t + 2, td, td + 1, td + 2, li, li + 1, li + 2}),
            zero, zero, ConstraintKind::AngularMomentumInertia, k);
        break;
      case InertiaModel::Reference:
        add_constraint(
            std::make_unique<detail::AutoDiffConstraint<detail::ReferenceMomentum>>(
                detail::ReferenceMomentum{reference->knots[static_cast<std::size_t>(k)].inertia},
                std::array<int, 9>{t, t + 1, t + 2, td, td + 1, td + 2, li, li + 1, li + 2}),
            zero, zero, ConstraintKind::AngularMomentumInertia, k);
        break;
      case InertiaModel::Ellipsoid: {
        const int ei = e(k), g = gamma(k);
        add_constraint(std::make_unique<detail::AutoDiffConstraint<detail::EllipsoidMomentum>>(
                           detail::EllipsoidMomentum{mass},
                           std::array<int, 15>{ei, ei + 1, ei + 2, g, g + 1, g + 2, t, t + 1, t + 2,
                                               td, td + 1, td + 2, li, li + 1, li + 2}),
                       zero, zero, ConstraintKind::AngularMomentumInertia, k);
        break;
      }
    }
  }

  // x[k+1] - x[k] - dt/2 (xd[k+1] + xd[k]) = rhs, per axis.
  void add_trapezoid(int k, int x0, int x1, int d0, int d1, ConstraintKind kind) {
    std::vector<LinearRow> rows(3);
    for (int c = 0; c < 3; ++c)
      rows[static_cast<std::size_t>(c)].terms = {
          {x1 + c, 1.0}, {x0 + c, -1.0}, {d1 + c, -0.5 * dt()}, {d0 + c, -0.5 * dt()}};
    add_constraint(std::make_unique<detail::LinearConstraint>(std::move(rows)), {0, 0, 0},
                   {0, 0, 0}, kind, k);
  }

  void add_interval_constraints() {
    const Vec3& g = problem.spec.gravity;
    for (int k = 0; k + 1 < N(); ++k) {
      add_trapezoid(k, r(k), r(k + 1), r_dot(k), r_dot(k + 1),
                    ConstraintKind::ComPositionIntegration);
      // (3d) with m ddr = sum_j f_j + m g substituted.
      std::vector<LinearRow> rows(3);
      for (int c = 0; c < 3; ++c) {
        auto& terms = rows[static_cast<std::size_t>(c)].terms;
        terms = {{r_dot(k + 1) + c, 1.0}, {r_dot(k) + c, -1.0}};
        for (int j = 0; j < kNumLegs; ++j) {
          if (stance(k + 1, j)) terms.emplace_back(f(k + 1, j) + c, -0.5 * dt() / mass);
          if (stance(k, j)) terms.emplace_back(f(k, j) + c, -0.5 * dt() / mass);
        }
      }
      add_constraint(std::make_unique<detail::LinearConstraint>(std::move(rows)),
                     {dt() * g.x(), dt() * g.y(), dt() * g.z()},
                     {dt() * g.x(), dt() * g.y(), dt() * g.z()},
                     ConstraintKind::ComVelocityIntegration, k);
      add_trapezoid(k, theta(k), theta(k + 1), theta_dot(k), theta_dot(k + 1),
                    ConstraintKind::ThetaIntegration);
      add_trapezoid(k, l(k), l(k + 1), l_dot(k), l_dot(k + 1),
                    ConstraintKind::AngularMomentumIntegration);
      for (int j = 0; j < kNumLegs; ++j) {
        if (!(stance(k, j) && stance(k + 1, j))) continue;
        std::vector<LinearRow> slip(2);
        for (int c = 0; c < 2; ++c)
          slip[static_cast<std::size_t>(c)].terms = {{p(k + 1, j) + c, 1.0}, {p(k, j) + c, -1.0}};
        add_constraint(std::make_unique<detail::LinearConstraint>(std::move(slip)), {0, 0}, {0, 0},
                       ConstraintKind::NoSlip, k, j);
      }
    }
  }

  // ---- costs -----------------------------------------------------------------------------

  void add_costs() {
    const HeuristicWeights& w = options.heuristics;
    std::vector<QuadraticTerm> terms;
    auto add_difference = [&](int a1, int a0, double weight) {
      if (weight <= 0.0 || (fixed(a1) && fixed(a0))) return;
      terms.push_back({{{a1, 1.0}, {a0, -1.0}}, 0.0, weight});
    };
    auto add_value = [&](int a, double coefficient, double target, double weight) {
      if (weight <= 0.0 || fixed(a)) return;
      terms.push_back({{{a, coefficient}}, target, weight});
    };
    for (int k = 0; k < N(); ++k) {
      for (int c = 0; c < 3; ++c) {
        add_value(theta_dot(k) + c, 1.0, 0.0, w.angular_rate * dt());
        add_value(l_dot(k) + c, 1.0, 0.0, w.angular_momentum_rate * dt());
        for (int j = 0; j < kNumLegs; ++j) add_value(f(k, j) + c, 1.0, 0.0, w.force * dt());
      }
      if (k + 1 == N()) continue;
      for (int c = 0; c < 3; ++c) {
        for (int j = 0; j < kNumLegs; ++j) {
          add_difference(p(k + 1, j) + c, p(k, j) + c, w.foot_velocity / dt());
          add_difference(f(k + 1, j) + c, f(k, j) + c, w.force_rate / dt());
        }
        if (model == InertiaModel::Ellipsoid) {
          add_difference(e(k + 1) + c, e(k) + c, w.ellipsoid_rate / dt());
          add_difference(gamma(k + 1) + c, gamma(k) + c, w.ellipsoid_rate / dt());
        }
      }
    }
    if (reference) add_tracking(terms);
    costs.push_back(std::make_unique<detail::QuadraticCost>(std::move(terms)));
    if (reference && model == InertiaModel::Ellipsoid) {
      for (int k = 0; k < N(); ++k) {
        const int ei = e(k), g = gamma(k);
        costs.push_back(std::make_unique<detail::AutoDiffCost<detail::InertiaTracking>>(
            detail::InertiaTracking{mass, options.tracking.inertia * dt(),
                                    reference->knots[static_cast<std::size_t>(k)].inertia},
            std::array<int, 6>{ei, ei + 1, ei + 2, g, g + 1, g + 2}));
      }
    }
    for (auto& cost : costs) cost->declare(sparsity);
  }

  // Psi_cen without the inertia term.
  void add_tracking(std::vector<QuadraticTerm>& terms) {
    const TrackingWeights& q = options.tracking;
    for (int k = 0; k < N(); ++k) {
      const ReferenceKnot& ref = reference->knots[static_cast<std::size_t>(k)];
      for (int c = 0; c < 3; ++c) {
        auto add = [&](int index, double coefficient, double target, double weight) {
          if (weight > 0.0 && !fixed(index))
            terms.push_back({{{index, coefficient}}, target, weight * dt()});
        };
        add(r(k) + c, 1.0, ref.com[c], q.com[c]);
        add(r_dot(k) + c, mass, ref.linear_momentum[c], q.linear_momentum[c]);
        add(l(k) + c, 1.0, ref.angular_momentum[c], q.angular_momentum[c]);
        for (int j = 0; j < kNumLegs; ++j) add(p(k, j) + c, 1.0, ref.feet(c, j), q.feet[c]);
      }
    }
  }

  // ---- descriptions ----------------------------------------------------------------------

  std::string describe(const ConstraintInfo& info) const {
    std::string text = to_string(info.kind);
    if (info.leg >= 0) text += fmt::format(", {}", motion::leg_name(info.leg));
    switch (info.kind) {
      case ConstraintKind::FrictionPyramid: text += fmt::format(", face {}", info.component); break;
      case ConstraintKind::NormalForce:
      case ConstraintKind::TerrainHeight:
      case ConstraintKind::EllipsoidMass: break;
      default: text += fmt::format(", {}", kAxis[std::clamp(info.component, 0, 2)]); break;
    }
    return text + ", " + where(info.knot);
  }

  // ---- trajectories <-> x ------------------------------------------------------------------

  Mat3 inertia_at(const double* x, int k) const {
    const Vec3 th(x[theta(k)], x[theta(k) + 1], x[theta(k) + 2]);
    switch (model) {
      case InertiaModel::Rigid: {
        const Mat3 R = rotation_from_rpy(th);
        return R * problem.robot.standing_inertia * R.transpose();
      }
      case InertiaModel::Reference: return reference->knots[static_cast<std::size_t>(k)].inertia;
      case InertiaModel::Ellipsoid:
        return ellipsoid_inertia(Vec3(x[e(k)], x[e(k) + 1], x[e(k) + 2]),
                                 Vec3(x[gamma(k)], x[gamma(k) + 1], x[gamma(k) + 2]), mass);
    }
    return Mat3::Identity();
  }
};

// ---- CentroidalNlp ---------------------------------------------------------------------------

CentroidalNlp::CentroidalNlp(const CentroidalProblem& problem, const CentroidalOptions& options,
                             const WholeBodyReference* reference)
    : impl_(std::make_unique<Impl>()) {
  impl_->problem = problem;
  impl_->options = options;
  if (reference) {
    check_reference(*reference, problem);
    impl_->reference = *reference;
  }
  const bool ellipsoid = options.ellipsoid.value_or(problem.ellipsoid_default());
  impl_->model = ellipsoid ? InertiaModel::Ellipsoid
                           : (reference ? InertiaModel::Reference : InertiaModel::Rigid);
  impl_->build();
}

CentroidalNlp::~CentroidalNlp() = default;
CentroidalNlp::CentroidalNlp(CentroidalNlp&&) noexcept = default;
CentroidalNlp& CentroidalNlp::operator=(CentroidalNlp&&) noexcept = default;

const CentroidalProblem& CentroidalNlp::problem() const { return impl_->problem; }
InertiaModel CentroidalNlp::inertia_model() const { return impl_->model; }
bool CentroidalNlp::has_tracking() const { return impl_->reference.has_value(); }
int CentroidalNlp::variables_per_knot() const { return impl_->nvk; }

KnotIndices CentroidalNlp::indices(int knot) const {
  const Impl& m = *impl_;
  ensure(knot >= 0 && knot < m.N(), "centroidal NLP: knot {} out of range [0, {})", knot, m.N());
  KnotIndices out;
  out.r = m.r(knot);
  out.r_dot = m.r_dot(knot);
  out.theta = m.theta(knot);
  out.theta_dot = m.theta_dot(knot);
  out.l = m.l(knot);
  out.l_dot = m.l_dot(knot);
  for (int j = 0; j < kNumLegs; ++j) {
    out.p[static_cast<std::size_t>(j)] = m.p(knot, j);
    out.f[static_cast<std::size_t>(j)] = m.f(knot, j);
  }
  if (m.model == InertiaModel::Ellipsoid) {
    out.e = m.e(knot);
    out.gamma = m.gamma(knot);
  }
  return out;
}

int CentroidalNlp::num_variables() const { return impl_->n; }
int CentroidalNlp::num_constraints() const { return static_cast<int>(impl_->g_lower.size()); }
const VecX& CentroidalNlp::variable_lower() const { return impl_->x_lower; }
const VecX& CentroidalNlp::variable_upper() const { return impl_->x_upper; }
const VecX& CentroidalNlp::constraint_lower() const { return impl_->g_lower_v; }
const VecX& CentroidalNlp::constraint_upper() const { return impl_->g_upper_v; }
const VecX& CentroidalNlp::variable_scale() const { return impl_->x_scale; }

double CentroidalNlp::objective(const double* x) const {
  double sum = 0.0;
  for (const auto& cost : impl_->costs) sum += cost->value(x);
  return sum;
}

void CentroidalNlp::objective_gradient(const double* x, double* gradient) const {
  std::fill(gradient, gradient + impl_->n, 0.0);
  for (const auto& cost : impl_->costs) cost->add_gradient(x, gradient);
}

bool CentroidalNlp::constraints(const double* x, double* g) const {
  bool ok = true;
  for (const auto& block : impl_->constraints) ok = block->evaluate(x, g) && ok;
  return ok;
}

const std::vector<int>& CentroidalNlp::jacobian_rows() const {
  return impl_->sparsity.jacobian_rows;
}
const std::vector<int>& CentroidalNlp::jacobian_cols() const {
  return impl_->sparsity.jacobian_cols;
}

void CentroidalNlp::jacobian_values(const double* x, double* values) const {
  for (const auto& block : impl_->constraints) block->jacobian(x, values);
}

const std::vector<int>& CentroidalNlp::hessian_rows() const { return impl_->sparsity.hessian_rows; }
const std::vector<int>& CentroidalNlp::hessian_cols() const { return impl_->sparsity.hessian_cols; }

void CentroidalNlp::hessian_values(const double* x, double objective_factor, const double* lambda,
                                   double* values) const {
  std::fill(values, values + impl_->sparsity.hessian_rows.size(), 0.0);
  if (objective_factor != 0.0)
    for (const auto& cost : impl_->costs) cost->add_hessian(x, objective_factor, values);
  for (const auto& block : impl_->constraints) block->hessian(x, lambda, values);
}

const ConstraintInfo& CentroidalNlp::constraint_info(int row) const {
  return impl_->infos.at(static_cast<std::size_t>(row));
}

std::string CentroidalNlp::describe_constraint(int row) const {
  return impl_->describe(constraint_info(row));
}

std::string CentroidalNlp::describe_variable(int index) const {
  const Impl& m = *impl_;
  ensure(index >= 0 && index < m.n, "centroidal NLP: variable {} out of range [0, {})", index, m.n);
  const int k = index / m.nvk;
  const int o = index % m.nvk;
  std::string name;
  if (o < detail::kOffsetFeet) {
    constexpr const char* kNames[] = {"r", "r_dot", "theta", "theta_dot", "l", "l_dot"};
    name = fmt::format("{}.{}", kNames[o / 3], kAxis[o % 3]);
  } else if (o < detail::kOffsetForces) {
    name = fmt::format("p_{}.{}", motion::leg_name((o - detail::kOffsetFeet) / 3), kAxis[o % 3]);
  } else if (o < detail::kOffsetE) {
    name = fmt::format("f_{}.{}", motion::leg_name((o - detail::kOffsetForces) / 3), kAxis[o % 3]);
  } else {
    name = fmt::format("{}.{}", o < detail::kOffsetGamma ? "e" : "gamma", kAxis[o % 3]);
  }
  return name + ", " + m.where(k);
}

const std::vector<std::string>& CentroidalNlp::contradictions() const {
  return impl_->contradictions;
}

VecX CentroidalNlp::row_violations(const double* x) const {
  const int m = num_constraints();
  VecX g(m);
  const bool ok = constraints(x, g.data());
  VecX out(m);
  for (int i = 0; i < m; ++i)
    out[i] = ok ? std::max({impl_->g_lower[static_cast<std::size_t>(i)] - g[i],
                            g[i] - impl_->g_upper[static_cast<std::size_t>(i)], 0.0})
                : kInf;
  return out;
}

double CentroidalNlp::max_violation(const double* x) const {
  double worst = num_constraints() > 0 ? row_violations(x).maxCoeff() : 0.0;
  for (int i = 0; i < impl_->n; ++i)
    worst = std::max({worst, impl_->x_lower[i] - x[i], x[i] - impl_->x_upper[i]});
  return worst;
}

VecX CentroidalNlp::pack(const CentroidalTrajectory& trajectory) const {
  const Impl& m = *impl_;
  ensure(static_cast<int>(trajectory.knots.size()) == m.N(),
         "centroidal NLP: initial guess has {} knots, the problem {}", trajectory.knots.size(),
         m.N());
  VecX x = VecX::Zero(m.n);
  auto put = [&x](int index, const Vec3& v) { x.segment<3>(index) = v; };
  for (int k = 0; k < m.N(); ++k) {
    const CentroidalKnot& knot = trajectory.knots[static_cast<std::size_t>(k)];
    put(m.r(k), knot.com);
    put(m.r_dot(k), knot.com_velocity);
    put(m.theta(k), knot.theta);
    put(m.theta_dot(k), knot.theta_rate);
    put(m.l(k), knot.angular_momentum);
    put(m.l_dot(k), knot.angular_momentum_rate);
    for (int j = 0; j < kNumLegs; ++j) {
      put(m.p(k, j), knot.feet.col(j));
      put(m.f(k, j), knot.forces.col(j));
    }
    if (m.model == InertiaModel::Ellipsoid) {
      put(m.e(k), knot.semi_axes);
      put(m.gamma(k), knot.ellipsoid_rpy);
    }
  }
  ensure(x.allFinite(), "centroidal NLP: initial guess has non-finite entries");
  return x.cwiseMax(m.x_lower).cwiseMin(m.x_upper);
}

CentroidalTrajectory CentroidalNlp::unpack(const double* x) const {
  const Impl& m = *impl_;
  CentroidalTrajectory out;
  out.robot = m.problem.robot.name;
  out.motion = m.problem.spec.name;
  out.mass = m.mass;
  out.ellipsoid = m.model == InertiaModel::Ellipsoid;
  out.knots.resize(static_cast<std::size_t>(m.N()));
  auto get = [x](int index) { return Vec3(x[index], x[index + 1], x[index + 2]); };
  Vec3 previous_gamma = m.problem.initial_ellipsoid.rpy;
  for (int k = 0; k < m.N(); ++k) {
    CentroidalKnot& knot = out.knots[static_cast<std::size_t>(k)];
    knot.time = m.problem.time(k);
    knot.com = get(m.r(k));
    knot.com_velocity = get(m.r_dot(k));
    knot.theta = get(m.theta(k));
    knot.theta_rate = get(m.theta_dot(k));
    knot.angular_momentum = get(m.l(k));
    knot.angular_momentum_rate = get(m.l_dot(k));
    for (int j = 0; j < kNumLegs; ++j) {
      knot.feet.col(j) = get(m.p(k, j));
      knot.forces.col(j) = get(m.f(k, j));
    }
    knot.contacts = m.problem.contacts[static_cast<std::size_t>(k)];
    knot.inertia = m.inertia_at(x, k);
    if (m.model == InertiaModel::Ellipsoid) {
      knot.semi_axes = get(m.e(k));
      knot.ellipsoid_rpy = get(m.gamma(k));
    } else {
      const Mat3 R = rotation_from_rpy(knot.theta);
      const EllipsoidFit fit =
          fit_ellipsoid(knot.inertia, m.mass, R * m.problem.ellipsoid_offset, previous_gamma);
      knot.semi_axes = fit.semi_axes;
      knot.ellipsoid_rpy = fit.rpy;
    }
    previous_gamma = knot.ellipsoid_rpy;
  }
  return out;
}

}  // namespace mato::centroidal
