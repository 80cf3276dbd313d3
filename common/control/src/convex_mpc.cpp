#include "mato/control/convex_mpc.hpp"

#include <cmath>
#include <limits>

#include "mato/control/orientation.hpp"
#include "mato/core/error.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/model/spatial.hpp"

namespace mato::control {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
Mat3 rot_z(double yaw) { return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix(); }
}  // namespace

ConvexMpc::ConvexMpc(const model::Model& model, std::array<model::FrameIndex, kNumLegs> foot_frames,
                     ConvexMpcSettings settings)
    : model_(model), data_(model), foot_frames_(foot_frames), settings_(std::move(settings)),
      gravity_z_(model.gravity.z()), model_mass_(model::total_mass(model)),
      inertia_body_(settings_.inertia.asDiagonal()),
      Ad_(static_cast<std::size_t>(settings_.horizon), MatX::Zero(kStates, kStates)),
      Bd_(static_cast<std::size_t>(settings_.horizon), MatX::Zero(kStates, kInputs)),
      A_(MatX::Zero(kStates, kStates)), B_(MatX::Zero(kStates, kInputs)),
      Bqp_(MatX::Zero(kStates * settings_.horizon, kInputs * settings_.horizon)),
      free_(static_cast<std::size_t>(settings_.horizon), SrbState::Zero()),
      x_ref_(static_cast<std::size_t>(settings_.horizon), SrbState::Zero()),
      contacts_(static_cast<std::size_t>(settings_.horizon)),
      planned_normal_(static_cast<std::size_t>(settings_.horizon)),
      residual_(VecX::Zero(kStates * settings_.horizon)),
      weighted_(MatX::Zero(kStates, kInputs * settings_.horizon)),
      problem_(num_variables(), kRowsPerStep * settings_.horizon),
      workspace_(num_variables(), kRowsPerStep * settings_.horizon),
      result_(num_variables(), kRowsPerStep * settings_.horizon) {
  ensure(settings_.horizon >= 1, "convex MPC: horizon must be >= 1, got {}", settings_.horizon);
  ensure(settings_.time_step > 0, "convex MPC: time_step must be > 0");
  ensure(settings_.mass > 0 && (settings_.inertia.array() > 0).all(),
         "convex MPC: mass and inertia must be > 0");
  ensure(settings_.alpha > 0, "convex MPC: alpha must be > 0 (it keeps the QP definite)");
  for (int i = 0; i < 12; ++i) {
    ensure(settings_.weights[static_cast<std::size_t>(i)] >= 0,
           "convex MPC: weights[{}] is negative", i);
    weights_[i] = settings_.weights[static_cast<std::size_t>(i)];
  }
}

SrbState ConvexMpc::srb_state(const ConfigVector& q, const VelocityVector& v,
                              const Vec3& rpy_hint) {
  SrbState x;
  model::center_of_mass(model_, data_, q, v);  // also forward kinematics
  com_now_ = data_.com;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    feet_now_.col(leg) =
        model::frame_placement(model_, data_, foot_frames_[static_cast<std::size_t>(leg)])
            .translation;
  }
  x.segment<3>(0) = unwrap_rpy_near(rpy_from_quaternion(Quat(q[6], q[3], q[4], q[5])), rpy_hint);
  x.segment<3>(3) = data_.com;
  x.segment<3>(6) = v.segment<3>(3);
  x.segment<3>(9) = data_.vcom;
  x[12] = gravity_z_;
  return x;
}

void ConvexMpc::continuous(double yaw, const LegVectors& lever, MatX& A, MatX& B) const {
  A.setZero(kStates, kStates);
  B.setZero(kStates, kInputs);
  const Mat3 Rz = rot_z(yaw);
  A.block<3, 3>(0, 6) = Rz.transpose();
  A.block<3, 3>(3, 9).setIdentity();
  A(11, 12) = 1.0;
  const Mat3 inertia_world_inv = (Rz * inertia_body_ * Rz.transpose()).inverse();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    B.block<3, 3>(6, 3 * leg) = inertia_world_inv * model::skew<double>(lever.col(leg));
    B.block<3, 3>(9, 3 * leg) = Mat3::Identity() / settings_.mass;
  }
}

void ConvexMpc::discretize(double yaw, const LegVectors& lever, MatX& Ad, MatX& Bd) const {
  // exp([A B; 0 0] dt) = I + [A B] dt + [A^2 AB] dt^2 / 2 exactly (the cubic term vanishes).
  MatX A, B;
  continuous(yaw, lever, A, B);
  const double dt = settings_.time_step;
  Ad = MatX::Identity(kStates, kStates) + dt * A + 0.5 * dt * dt * A * A;
  Bd = dt * B + 0.5 * dt * dt * A * B;
}

qp::Status ConvexMpc::solve(const Plan& plan, const ReferenceClock& clock, const ConfigVector& q,
                            const VelocityVector& v) {
  const int n = settings_.horizon;
  const double dt = settings_.time_step;
  sample_reference(plan, clock, 0.0, ref_, scratch_);
  const SrbState x0 = srb_state(q, v, ref_.rpy);
  const ContactSet stance_now = ref_.knot.contacts;
  const Vec3 plan_com_now = ref_.knot.com;

  // Linearize each step about the plan's yaw with the plan's lever arms (allocation-free
  // versions of continuous() / discretize()).
  for (int i = 0; i < n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    sample_reference(plan, clock, i * dt, ref_, scratch_);
    contacts_[ii] = ref_.knot.contacts;
    for (int leg = 0; leg < kNumLegs; ++leg)
      planned_normal_[ii][static_cast<std::size_t>(leg)] = ref_.knot.forces(2, leg);
    const Mat3 Rz = rot_z(ref_.rpy.z());
    A_.setZero();
    A_.block<3, 3>(0, 6) = Rz.transpose();
    A_.block<3, 3>(3, 9).setIdentity();
    A_(11, 12) = 1.0;
    B_.setZero();
    const Mat3 inertia_world_inv = (Rz * inertia_body_ * Rz.transpose()).inverse();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 com = com_now_ + (ref_.knot.com - plan_com_now);
      const bool planted =
          stance_now[static_cast<std::size_t>(leg)] && contacts_[ii][static_cast<std::size_t>(leg)];
      const Vec3 lever = (planted ? Vec3(feet_now_.col(leg)) : Vec3(ref_.knot.feet.col(leg))) - com;
      B_.block<3, 3>(6, 3 * leg) = inertia_world_inv * model::skew<double>(lever);
      B_.block<3, 3>(9, 3 * leg) = Mat3::Identity() / settings_.mass;
    }
    MatX& Ad = Ad_[ii];
    MatX& Bd = Bd_[ii];
    Ad.setIdentity();
    Ad.noalias() += dt * A_;
    Ad.noalias() += (0.5 * dt * dt) * A_ * A_;
    Bd.noalias() = dt * B_;
    Bd.noalias() += (0.5 * dt * dt) * A_ * B_;

    sample_reference(plan, clock, (i + 1) * dt, ref_, scratch_);
    SrbState& xr = x_ref_[ii];
    xr.segment<3>(0) = ref_.rpy;
    xr.segment<3>(3) = ref_.knot.com;
    xr.segment<3>(6) = ref_.knot.v.segment<3>(3);
    xr.segment<3>(9) = ref_.knot.h.head<3>() / model_mass_;
    xr[12] = gravity_z_;
  }

  // Condense: block (i, s) of Bqp is x[i+1]'s response to u[s].
  Bqp_.setZero();
  for (int i = 0; i < n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    Bqp_.block(kStates * i, kInputs * i, kStates, kInputs) = Bd_[ii];
    for (int s = 0; s < i; ++s) {
      Bqp_.block(kStates * i, kInputs * s, kStates, kInputs).noalias() =
          Ad_[ii] * Bqp_.block(kStates * (i - 1), kInputs * s, kStates, kInputs);
    }
    free_[ii].noalias() = Ad_[ii] * (i == 0 ? x0 : free_[ii - 1]);
    residual_.segment<kStates>(kStates * i) = weights_.cwiseProduct(free_[ii] - x_ref_[ii]);
  }
  MatX& P = problem_.P;
  P.setZero();
  const SrbState sqrt_w = weights_.cwiseSqrt();
  for (int i = 0; i < n; ++i) {
    const int cols = kInputs * (i + 1);
    auto W = weighted_.leftCols(cols);
    W.noalias() = sqrt_w.asDiagonal() * Bqp_.block(kStates * i, 0, kStates, cols);
    P.topLeftCorner(cols, cols).selfadjointView<Eigen::Lower>().rankUpdate(W.transpose());
  }
  P.diagonal().array() += settings_.alpha;
  P.triangularView<Eigen::StrictlyUpper>() = P.transpose();
  problem_.q.noalias() = Bqp_.transpose() * residual_;

  // Constraints.
  const double mu = settings_.friction;
  problem_.C.setZero();
  for (int s = 0; s < n; ++s) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int var = kInputs * s + 3 * leg;
      const int row = kRowsPerStep * s + 4 * leg;
      if (!contacts_[static_cast<std::size_t>(s)][static_cast<std::size_t>(leg)]) {
        problem_.x_min.segment<3>(var).setZero();
        problem_.x_max.segment<3>(var).setZero();
        problem_.l.segment<4>(row).setConstant(-kInf);
        problem_.u.segment<4>(row).setConstant(kInf);
        continue;
      }
      // The cap, or the plan's own push where larger: the same bound as the full-centroidal MPC's.
      const double cap =
          std::max(settings_.max_normal_force,
                   planned_normal_[static_cast<std::size_t>(s)][static_cast<std::size_t>(leg)]);
      problem_.x_min.segment<3>(var) << -kInf, -kInf, 0.0;
      problem_.x_max.segment<3>(var) << kInf, kInf, cap;
      problem_.C.block<4, 3>(row, var) << 1, 0, -mu, -1, 0, -mu, 0, 1, -mu, 0, -1, -mu;
      problem_.l.segment<4>(row).setConstant(-kInf);
      problem_.u.segment<4>(row).setZero();
    }
  }
  const qp::Status status =
      warm_ ? qp::solve(problem_, settings_.qp, result_.active, workspace_, result_)
            : qp::solve(problem_, settings_.qp, workspace_, result_);
  warm_ = status == qp::Status::Solved;
  return status;
}

LegVectors ConvexMpc::first_forces() const {
  LegVectors f;
  for (int leg = 0; leg < kNumLegs; ++leg) f.col(leg) = result_.x.segment<3>(3 * leg);
  return f;
}

}  // namespace mato::control
