#include "mato/check/dynamics_checks.hpp"

#include <array>
#include <cmath>

#include "mato/model/centroidal.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/crba.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/model/rnea.hpp"

namespace mato::check {

namespace {

constexpr std::array<const char*, 6> kBaseRows = {"force x",  "force y",  "force z",
                                                  "moment x", "moment y", "moment z"};
constexpr std::array<const char*, 6> kBaseTangent = {"base x",     "base y",     "base z",
                                                     "base rot x", "base rot y", "base rot z"};

// sum_legs J_leg(q)^T f_leg, nv. Needs forward_kinematics(q) on data.pin.
VecX contact_generalised_force(const CheckModel& cm, CheckData& data,
                               const motion::TrajectoryKnot& knot) {
  const int nv = cm.model.nv;
  VecX out = VecX::Zero(nv);
  MatX J(3, nv);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    J.setZero();
    model::frame_point_jacobian(cm.model, data.pin, cm.feet[static_cast<std::size_t>(leg)], J);
    out.noalias() += J.transpose() * knot.forces.col(leg);
  }
  return out;
}

// Free-flight joint torque the stored joint accelerations need: base rows of
// M [a_b; a_j] + b = J^T f solved for a_b, then the joint rows give tau*.
VecX flight_joint_torque(const CheckModel& cm, CheckData& data, const motion::TrajectoryKnot& knot,
                         const VecX& v_next, double dt) {
  const int nv = cm.model.nv, nj = nv - 6;
  const MatX& M = model::crba(cm.model, data.pin, knot.q);
  const VecX b = model::nonlinear_effects(cm.model, data.pin, knot.q, knot.v);
  model::forward_kinematics(cm.model, data.pin, knot.q);
  const VecX Jf = contact_generalised_force(cm, data, knot);
  const VecX aj = (v_next.tail(nj) - knot.v.tail(nj)) / dt;
  const Vec6 ab = M.topLeftCorner<6, 6>().ldlt().solve(Jf.head<6>() - b.head<6>() -
                                                       M.topRightCorner(6, nj) * aj);
  return M.bottomLeftCorner(nj, 6) * ab + M.bottomRightCorner(nj, nj) * aj + b.tail(nj) -
         Jf.tail(nj);
}

}  // namespace

VecX euler_residual(const CheckModel& cm, CheckData& data, const motion::TrajectoryKnot& knot,
                    const VecX& v_next, double dt) {
  const VecX a = (v_next - knot.v) / dt;
  VecX r = model::rnea(cm.model, data.pin, knot.q, knot.v, a);  // M a + b, armature included
  r.tail(kNumJoints) -= knot.tau;
  model::forward_kinematics(cm.model, data.pin, knot.q);
  r -= contact_generalised_force(cm, data, knot);
  return r;
}

DynamicsResults check_dynamics(const CheckModel& cm, CheckData& data,
                               const motion::Trajectory& trajectory) {
  DynamicsResults out;
  const double bound = cm.bounds.dynamics_fraction * cm.weight;
  const int nv = cm.model.nv;
  VecX tangent(nv);
  for (std::size_t k = 0; k + 1 < trajectory.size(); ++k) {
    const motion::TrajectoryKnot& knot = trajectory.knots[k];
    const motion::TrajectoryKnot& next = trajectory.knots[k + 1];
    const double dt = next.time - knot.time;
    const int ik = static_cast<int>(k);
    const bool into_touchdown = data.knots[k + 1].touchdown;
    const VecX v_next = into_touchdown ? data.knots[k + 1].v_before : VecX(next.v);

    // No stance leg over [k, k+1]: the physics is momentum conservation, whatever step the
    // planner took; any step that is not exactly Euler moves the base by other velocities.
    const bool flight = motion::count(knot.contacts) == 0;

    // Positions follow the stored velocities (by construction of v- into a touchdown).
    if (!into_touchdown) {
      model::difference(cm.model, knot.q, next.q, tangent);
      const VecX e = tangent / dt - next.v;
      for (int i = flight ? 6 : 0; i < nv; ++i) {
        out.integration.consider(
            std::abs(e[i]), cm.bounds.integration, ik + 1, next.time,
            i < 6 ? kBaseTangent[static_cast<std::size_t>(i)] : cm.joint_name(i - 6));
      }
    }

    if (!flight) {
      const VecX r = euler_residual(cm, data, knot, v_next, dt);
      for (int i = 0; i < 6; ++i) {
        out.base.consider(std::abs(r[i]), bound, ik, knot.time,
                          kBaseRows[static_cast<std::size_t>(i)]);
      }
      for (int j = 0; j < kNumJoints; ++j) {
        out.joints.consider(std::abs(r[6 + j]), bound, ik, knot.time, cm.joint_name(j));
      }
      continue;
    }

    // Flight: momentum balance of the base, free-flight torque of the joints.
    const Vec6 h0 = model::centroidal_momentum(cm.model, data.pin, knot.q, knot.v);
    const Vec3 com = data.pin.com;
    // Into a touchdown v- carries the flight's momentum by construction (kinematics.hpp), so
    // that interval judges only the joints.
    const Vec6 h1 = model::centroidal_momentum(cm.model, data.pin, next.q, v_next);
    Vec6 expected = Vec6::Zero();
    expected.head<3>() = cm.mass * cm.spec.gravity;
    model::forward_kinematics(cm.model, data.pin, knot.q);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 p =
          model::frame_placement(cm.model, data.pin, cm.feet[static_cast<std::size_t>(leg)])
              .translation;
      expected.head<3>() += knot.forces.col(leg);
      expected.tail<3>() += (p - com).cross(Vec3(knot.forces.col(leg)));
    }
    const Vec6 r = (h1 - h0) / dt - expected;
    for (int i = 0; i < 6 && !into_touchdown; ++i) {
      // Rows 3-5: rate of the angular momentum about the CoM against the moment of the forces.
      out.momentum.consider(std::abs(r[i]), bound, ik, knot.time,
                            kBaseRows[static_cast<std::size_t>(i)]);
    }
    const VecX tau_needed = flight_joint_torque(cm, data, knot, v_next, dt);
    for (int j = 0; j < kNumJoints; ++j) {
      out.joints.consider(std::abs(tau_needed[j] - knot.tau[j]), bound, ik, knot.time,
                          cm.joint_name(j));
    }
  }
  if (cm.contact_free) out.base.note = "contact-free motion: the base is judged by momentum";
  return out;
}

}  // namespace mato::check
