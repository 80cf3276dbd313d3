#include "mato/wholebody/knot_constraints.hpp"

#include <cmath>

#include "contact_geometry.hpp"
#include "mato/core/error.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/motion/terrain_distance.hpp"
#include "mato/ocp/constraint_penalty.hpp"
#include "so3.hpp"

namespace mato::wholebody {

namespace {

using detail::foot_position;
using detail::tangents;

constexpr double kDistanceUnit = 0.1;  // m: a row value of 0.01 is 1 mm
constexpr double kAngleUnit = 1.0;     // rad
constexpr double kSpeedUnit = 1.0;     // m/s: a row value of 0.01 is 1 cm/s

// The five rows a . f <= 0 of the pyramid inscribed in the cone |f_t| <= mu f_n.
std::array<Vec3, 5> inscribed_pyramid(const Vec3& n, double mu) {
  Vec3 t1, t2;
  tangents(n, t1, t2);
  const double m = mu / std::sqrt(2.0);
  return {-n, t1 - m * n, -t1 - m * n, t2 - m * n, -t2 - m * n};
}

// Signed distance of a sphere of `radius` at p to the terrain's solids (faces, and the edges
// of gaps, boxes and ramps), and its gradient. +inf where there is no terrain at all.
double sphere_distance(const motion::Terrain& terrain, const Vec3& p, double radius, Vec3& grad) {
  const motion::TerrainDistance solid = motion::terrain_distance(terrain, p);
  grad = solid.direction;
  return solid.distance - radius;
}

}  // namespace

KnotConstraintData::KnotConstraintData(const model::Model& model, int rows, int nu)
    : g(VecX::Zero(rows)), Gx(MatX::Zero(rows, 2 * model.nv)), Gu(MatX::Zero(rows, nu)),
      point_J(MatX::Zero(3, model.nv)) {}

KnotConstraints::KnotConstraints(std::shared_ptr<const model::Model> model,
                                 std::array<model::FrameIndex, kNumLegs> feet,
                                 KnotConstraintSettings settings)
    : model_(std::move(model)), feet_(feet), settings_(std::move(settings)) {
  ensure(model_ != nullptr, "KnotConstraints: model must not be null");
  ensure(settings_.friction > 0.0 && std::isfinite(settings_.friction),
         "KnotConstraints: friction coefficient must be positive, got {}", settings_.friction);
  ensure(settings_.body_weight > 0.0, "KnotConstraints: body weight must be positive");
  ensure(settings_.time_step > 0.0, "KnotConstraints: time step must be positive");
  const int contacts = motion::count(settings_.contacts);
  const int nj = model_->nv - 6;
  switch (settings_.kind) {
    case KnotConstraintKind::Running: {
      add_group("friction", ConstraintKind::Inequality, 5 * contacts);
      if (settings_.terrain) {
        add_group("clearance", ConstraintKind::Inequality,
                  kNumLegs - contacts - motion::count(settings_.liftoff));
      }
      add_group("foothold", ConstraintKind::Proximal, 2 * motion::count(settings_.landing));
      if (settings_.stance_speed > 0.0)
        add_group("stance_speed", ConstraintKind::Inequality, 6 * contacts);
      break;
    }
    case KnotConstraintKind::Impact:
      add_group("impulse_friction", ConstraintKind::Inequality, 5 * contacts);
      if (settings_.terrain) {
        add_group("touchdown", ConstraintKind::Equality, motion::count(settings_.landing));
      }
      break;
    case KnotConstraintKind::Terminal:
      // The last state ends the plan: its swing feet above the terrain, its stance feet at rest.
      if (settings_.terrain)
        add_group("clearance", ConstraintKind::Inequality, kNumLegs - contacts);
      if (settings_.stance_speed > 0.0)
        add_group("stance_speed", ConstraintKind::Inequality, 6 * contacts);
      if (settings_.final_orientation) add_group("final_orientation", ConstraintKind::Equality, 3);
      break;
  }
  add_group("joint_position", ConstraintKind::Inequality, 2 * nj);
  add_group("joint_velocity", ConstraintKind::Inequality, 2 * nj);
  if (settings_.kind == KnotConstraintKind::Running) {
    add_group("torque", ConstraintKind::Inequality, 2 * nj);
    int lines = 0;
    for (const auto& l : settings_.torque_speed) lines += l ? 1 : 0;
    add_group("torque_speed", ConstraintKind::Inequality, 4 * lines);
  }
  multipliers_ = std::make_shared<ConstraintMultipliers>();
  multipliers_->lambda = VecX::Zero(rows_);
}

void KnotConstraints::add_group(const std::string& name, ConstraintKind kind, int size) {
  if (size <= 0) return;
  groups_.push_back({name, kind, rows_, size});
  row_kind_.insert(row_kind_.end(), static_cast<std::size_t>(size), kind);
  rows_ += size;
}

std::unique_ptr<KnotConstraintData> KnotConstraints::create_data(int nu) const {
  return std::make_unique<KnotConstraintData>(*model_, rows_, nu);
}

void KnotConstraints::evaluate(const model::Data& data, KnotConstraintData& work,
                               const ConstVecRef& q, const ConstVecRef& v, const ConstVecRef& u,
                               const ConstVecRef& lambda, std::span<const Vec3> anchors) const {
  compute<false>(data, work, q, v, u, lambda, nullptr, nullptr, anchors, nullptr, nullptr);
}

void KnotConstraints::evaluate_diff(const model::Data& data, KnotConstraintData& work,
                                    const ConstVecRef& q, const ConstVecRef& v,
                                    const ConstVecRef& u, const ConstVecRef& lambda,
                                    const Eigen::Ref<const MatX>& lambda_x,
                                    const Eigen::Ref<const MatX>& lambda_u,
                                    std::span<const Vec3> anchors, const MatX* contact_J,
                                    const MatX* contact_dv_dq) const {
  compute<true>(data, work, q, v, u, lambda, &lambda_x, &lambda_u, anchors, contact_J,
                contact_dv_dq);
}

template <bool Diff>
void KnotConstraints::compute(const model::Data& data, KnotConstraintData& work,
                              const ConstVecRef& q, const ConstVecRef& v, const ConstVecRef& u,
                              const ConstVecRef& lambda, const MatRefs* lambda_x,
                              const MatRefs* lambda_u, std::span<const Vec3> anchors,
                              const MatX* contact_J, const MatX* contact_dv_dq) const {
  const model::Model& m = *model_;
  const int nv = m.nv;
  const int nj = nv - 6;
  const int nu = static_cast<int>(u.size());
  if (Diff) {
    work.Gx.setZero();
    work.Gu.setZero();
  }
  int row = 0;
  const bool impact = settings_.kind == KnotConstraintKind::Impact;
  const bool running = settings_.kind == KnotConstraintKind::Running;

  // Friction pyramid on forces (running) or impulses (impact), normalised by body weight.
  if (running || impact) {
    const double unit = settings_.body_weight * (impact ? settings_.time_step : 1.0);
    int c = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!settings_.contacts[static_cast<std::size_t>(leg)]) continue;
      const Vec3 f = lambda.segment<3>(3 * c);
      for (const Vec3& a : inscribed_pyramid(settings_.normals[leg], settings_.friction)) {
        work.g[row] = a.dot(f) / unit;
        if (Diff) {
          work.Gx.row(row).noalias() = (a.transpose() / unit) * lambda_x->middleRows(3 * c, 3);
          if (nu > 0)
            work.Gu.row(row).noalias() = (a.transpose() / unit) * lambda_u->middleRows(3 * c, 3);
        }
        ++row;
      }
      ++c;
    }
  }
  // Feet against the terrain: swing clearance (running, terminal), landing on the surface (impact).
  const bool terminal = settings_.kind == KnotConstraintKind::Terminal;
  if (settings_.terrain) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const bool stance = settings_.contacts[static_cast<std::size_t>(leg)];
      const bool landing = settings_.landing[static_cast<std::size_t>(leg)];
      const bool liftoff = settings_.liftoff[static_cast<std::size_t>(leg)];
      if ((running && (stance || liftoff)) || (impact && !landing) || (terminal && stance))
        continue;
      Vec3 grad;
      const Vec3 foot = foot_position(m, data, feet_[leg]);
      const double d = sphere_distance(*settings_.terrain, foot, settings_.foot_radius, grad);
      const double sign = impact ? 1.0 : -1.0;  // clearance: -d <= 0; touchdown: d = 0
      if (!std::isfinite(d) || (impact && !settings_.terrain->supported(foot.x(), foot.y()))) {
        // No terrain anywhere: a swing foot is free. A landing foot over a gap has no surface
        // to move to; the row stays 0 (CEN places footholds on supported terrain, and mato check
        // reports a foot that lands in the air).
        work.g[row] = impact ? 0.0 : -1.0;
      } else {
        // Clearance rows keep the per-leg margin: -(d - clearance) <= 0.
        const double target = impact ? 0.0 : settings_.clearance[static_cast<std::size_t>(leg)];
        work.g[row] = sign * (d - target) / kDistanceUnit;
        if (Diff) {
          model::frame_point_jacobian(m, data, feet_[leg], work.point_J);
          work.Gx.row(row).head(nv).noalias() =
              (sign / kDistanceUnit) * grad.transpose() * work.point_J;
        }
      }
      ++row;
    }
  }
  // Feet that landed at this knot, horizontally at their anchors.
  if (running && motion::count(settings_.landing) > 0) {
    int c = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!settings_.contacts[static_cast<std::size_t>(leg)]) continue;
      const int contact = c++;
      if (!settings_.landing[static_cast<std::size_t>(leg)]) continue;
      ensure(static_cast<int>(anchors.size()) > contact, "KnotConstraints: no anchor for leg {}",
             leg);
      const Vec3 e =
          (foot_position(m, data, feet_[leg]) - anchors[static_cast<std::size_t>(contact)]) /
          kDistanceUnit;
      work.g.segment<2>(row) = e.head<2>();
      if (Diff) {
        model::frame_point_jacobian(m, data, feet_[leg], work.point_J);
        work.Gx.block(row, 0, 2, nv) = work.point_J.topRows<2>() / kDistanceUnit;
      }
      row += 2;
    }
  }
  // Stance feet (nearly) at rest at the knot's state: +-(J v)_i - band <= 0.
  if ((running || terminal) && settings_.stance_speed > 0.0) {
    const double band = settings_.stance_speed / kSpeedUnit;
    int c = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!settings_.contacts[static_cast<std::size_t>(leg)]) continue;
      Vec3 speed;
      if (Diff) {
        ensure(contact_J && contact_dv_dq,
               "KnotConstraints: stance_speed rows need the contact derivatives");
        speed = contact_J->middleRows(3 * c, 3) * v / kSpeedUnit;
      } else {
        model::frame_point_jacobian(m, data, feet_[leg], work.point_J);
        speed = work.point_J * v / kSpeedUnit;
      }
      for (int i = 0; i < 3; ++i) {
        work.g[row + i] = speed[i] - band;
        work.g[row + 3 + i] = -speed[i] - band;
        if (Diff) {
          const auto dq = contact_dv_dq->row(3 * c + i) / kSpeedUnit;
          const auto dv = contact_J->row(3 * c + i) / kSpeedUnit;
          work.Gx.row(row + i).head(nv) = dq;
          work.Gx.row(row + i).tail(nv) = dv;
          work.Gx.row(row + 3 + i).head(nv) = -dq;
          work.Gx.row(row + 3 + i).tail(nv) = -dv;
        }
      }
      row += 6;
      ++c;
    }
  }
  // The base at the required final orientation: e = log(R R_final^T), world frame, whose
  // derivative along the state's (left) rotation tangent is J_left(e)^-1.
  if (terminal && settings_.final_orientation) {
    const Mat3 R = Quat(q.segment<4>(3)).normalized().toRotationMatrix();
    const Vec3 e = so3::log(R * settings_.final_orientation->toRotationMatrix().transpose());
    work.g.segment<3>(row) = e / kAngleUnit;
    if (Diff) work.Gx.block<3, 3>(row, 3) = so3::left_jacobian_inverse(e) / kAngleUnit;
    row += 3;
  }
  // Joint positions (rad), velocities and torques (by their limits).
  for (int j = 0; j < nj; ++j) {
    const int iq = 7 + j, iv = 6 + j;
    work.g[row] = (q[iq] - m.upper_position_limit[iq]) / kAngleUnit;
    work.g[row + 1] = (m.lower_position_limit[iq] - q[iq]) / kAngleUnit;
    if (Diff) {
      work.Gx(row, iv) = 1.0 / kAngleUnit;
      work.Gx(row + 1, iv) = -1.0 / kAngleUnit;
    }
    row += 2;
  }
  for (int j = 0; j < nj; ++j) {
    const int iv = 6 + j;
    const double limit = m.velocity_limit[iv];
    work.g[row] = (v[iv] - limit) / limit;
    work.g[row + 1] = (-v[iv] - limit) / limit;
    if (Diff) {
      work.Gx(row, nv + iv) = 1.0 / limit;
      work.Gx(row + 1, nv + iv) = -1.0 / limit;
    }
    row += 2;
  }
  if (running) {
    for (int j = 0; j < nj; ++j) {
      const double limit = m.effort_limit[6 + j];
      work.g[row] = (u[j] - limit) / limit;
      work.g[row + 1] = (-u[j] - limit) / limit;
      if (Diff) {
        work.Gu(row, j) = 1.0 / limit;
        work.Gu(row + 1, j) = -1.0 / limit;
      }
      row += 2;
    }
    // |tau| + k |w| <= stall as its four linear faces s1 tau + s2 k w <= stall.
    for (int j = 0; j < nj; ++j) {
      if (!settings_.torque_speed[static_cast<std::size_t>(j)]) continue;
      const model::TorqueSpeedLine& line = *settings_.torque_speed[static_cast<std::size_t>(j)];
      const double k = line.stall_torque / line.no_load_speed;
      for (const double s1 : {1.0, -1.0}) {
        for (const double s2 : {1.0, -1.0}) {
          work.g[row] = (s1 * u[j] + s2 * k * v[6 + j] - line.stall_torque) / line.stall_torque;
          if (Diff) {
            work.Gu(row, j) = s1 / line.stall_torque;
            work.Gx(row, nv + 6 + j) = s2 * k / line.stall_torque;
          }
          ++row;
        }
      }
    }
  }
  ensure(row == rows_, "KnotConstraints: {} rows computed for a layout of {}", row, rows_);
  if (settings_.margin != 0.0) {
    for (int i = 0; i < rows_; ++i) {
      if (row_kind_[static_cast<std::size_t>(i)] == ConstraintKind::Inequality)
        work.g[i] += settings_.margin;
    }
  }
}

double KnotConstraints::penalty_value(const KnotConstraintData& work) const {
  return ocp::penalty_value(work.g, row_kind_, *multipliers_);
}

void KnotConstraints::add_penalty_derivatives(const KnotConstraintData& work,
                                              ocp::ActionData& out) const {
  ocp::add_penalty_derivatives(work.g, work.Gx, work.Gu, row_kind_, *multipliers_, out);
}

std::vector<double> KnotConstraints::violations(const KnotConstraintData& work) const {
  return ocp::group_violations(work.g, groups_);
}

void KnotConstraints::update_multipliers(const KnotConstraintData& work) const {
  ocp::update_multipliers(work.g, row_kind_, *multipliers_);
}

}  // namespace mato::wholebody
