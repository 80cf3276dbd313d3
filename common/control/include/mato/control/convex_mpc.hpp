#pragma once
// The original convex MPC of Di Carlo et al. (2018), the paper's baseline (Fig. 8): a single
// rigid body with constant inertia, 13 states x = [theta (rpy), p, omega, v, g] (g the scalar
// gravity, the 13th state), inputs the four foot forces, dynamics linearized about the yaw:
//   dtheta/dt = Rz(psi)' omega,  dp/dt = v,
//   domega/dt = I_w^-1 sum r_j x f_j,  I_w = Rz(psi) I_body Rz(psi)',
//   dv/dt = sum f_j / m + (0, 0, g).
// The body's position p and velocity v are the robot's CoM (the rigid body's own, measured
// through the model; on the plan, its com and linear momentum / mass), omega the base's.
// Per horizon step the yaw psi comes from the plan; the lever arms are those of the original
// code: a foot on the ground now stays where it is measured, a foot landing later is at the
// plan's foothold, and the CoM moves from its measured position as the plan's does.
// The controller's own mass and inertia are parameters (robots.md: 9 kg). Discretized exactly (the
// system is nilpotent, as in centroidal_dynamics.hpp), condensed and solved as a dense QP
//   min sum |x[i] - x_ref[i]|^2_Q + alpha |u[i]|^2,
// friction pyramid mu, 0 <= f_z <= f_max, swing legs f = 0. Defaults from robots.md.
#include <array>
#include <vector>

#include "mato/control/reference_clock.hpp"
#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/qp/qp.hpp"

namespace mato::control {

struct ConvexMpcSettings {
  int horizon = 10;
  double time_step = 0.026;
  double mass = 9.0;
  Vec3 inertia = Vec3(0.07, 0.26, 0.242);  // body frame, about the body's CoM
  // Q on (rpy, p, omega, v), in that order.
  std::array<double, 12> weights{0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1};
  double alpha = 4e-5;
  // Friction and the force cap are the full-centroidal MPC's (CentroidalMpcSettings), so that
  // the Fig. 8 comparison differs in the model only: the plans' mu 0.6 (robots.md's controller
  // used 0.4) and 150 N per foot, raised to the plan's own normal force where that is larger
  // (robots.md: 120 N, below the twisting jump's 160-291 N push-off).
  double friction = 0.6;
  double max_normal_force = 150.0;
  qp::Settings qp;
};

using SrbState = Eigen::Matrix<double, 13, 1>;

class ConvexMpc {
 public:
  static constexpr int kStates = 13;
  static constexpr int kInputs = 12;
  static constexpr int kRowsPerStep = 4 * kNumLegs;  // pyramid faces (f_z is a variable bound)

  ConvexMpc(const model::Model& model, std::array<model::FrameIndex, kNumLegs> foot_frames,
            ConvexMpcSettings settings);

  const ConvexMpcSettings& settings() const { return settings_; }
  int num_variables() const { return kInputs * settings_.horizon; }

  // The SRB state of a robot state: rpy (unwrapped near rpy_hint), CoM position, base angular
  // velocity (world), CoM velocity, g.
  SrbState srb_state(const ConfigVector& q, const VelocityVector& v, const Vec3& rpy_hint);

  qp::Status solve(const Plan& plan, const ReferenceClock& clock, const ConfigVector& q,
                   const VelocityVector& v);
  // Forces of the first step (column = leg).
  LegVectors first_forces() const;
  const qp::Problem& problem() const { return problem_; }
  const qp::Result& result() const { return result_; }
  const std::vector<ContactSet>& contacts() const { return contacts_; }

  // Continuous and exactly discretized SRB dynamics at yaw psi with lever arms r (column = leg).
  void continuous(double yaw, const LegVectors& lever, MatX& A, MatX& B) const;
  void discretize(double yaw, const LegVectors& lever, MatX& Ad, MatX& Bd) const;

 private:
  const model::Model& model_;
  model::Data data_;
  std::array<model::FrameIndex, kNumLegs> foot_frames_;
  LegVectors feet_now_ = LegVectors::Zero();  // measured, from srb_state()
  Vec3 com_now_ = Vec3::Zero();
  ConvexMpcSettings settings_;
  double gravity_z_;
  double model_mass_;
  Mat3 inertia_body_;
  std::vector<MatX> Ad_, Bd_;
  MatX A_, B_;                          // continuous scratch
  MatX Bqp_;                            // 13 N x 12 N, block lower triangular
  std::vector<SrbState> free_, x_ref_;  // free response x[1..N], reference x[1..N]
  std::vector<ContactSet> contacts_;
  std::vector<std::array<double, kNumLegs>> planned_normal_;  // the plan's f_z per step and leg
  SrbState weights_ = SrbState::Zero();                       // Q diagonal
  VecX residual_;                                             // 13 N
  MatX weighted_;                                             // 13 x 12 N
  ReferencePoint ref_, scratch_;
  qp::Problem problem_;
  qp::Workspace workspace_;
  qp::Result result_;
  bool warm_ = false;
};

}  // namespace mato::control
