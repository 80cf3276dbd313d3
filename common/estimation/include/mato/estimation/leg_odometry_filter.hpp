#pragma once
// Base position and velocity from leg kinematics and the IMU: a linear Kalman filter in the
// world frame in the manner published for the MIT Cheetah 3 and Mini Cheetah (Bledt et al.,
// IROS 2018), written here from that description.
//
// State (18): base position p, base velocity v, and the four foot positions p_i (world).
// Prediction with the IMU's acceleration a = R f + g:
//   p <- p + dt v + dt^2 / 2 a,   v <- v + dt a,   p_i <- p_i,
// process noise on p, v and the feet; a foot with trust 0 (in swing) gets a large noise so
// that it follows the kinematics instead of dragging the base.
// Measurements (28), per foot:
//   p_i - p = R r_i(q)                          (kinematics; trusted in swing and stance)
//   v = omega_i x (rho z) - (omega x R r_i + R J_i(q) qd_i)
//                                               (a standing foot sphere of radius rho rolls
//                                               without slipping: standing_foot_base_velocity)
//   p_i.z = ground height + foot radius         (a standing foot is on the ground)
// The last two carry information in proportion to the foot's contact trust (variance / trust)
// and are left out for a foot with trust 0. A standing foot that slips (a landing foot sliding,
// a foot on a low-friction patch) says a velocity the others and the IMU do not: with a slip
// gate of g standard deviations, a foot whose velocity innovation e has Mahalanobis distance
// d = sqrt(e^T S^-1 e) > g (S: the predicted velocity covariance plus the measurement's) has
// its velocity and height variances scaled by exp((d^2 - g^2) / g^2), a soft chi-square gate
// (continuous at the gate, a foot at 2 g weighs e^-3 of a good one); until the next correction
// its position state also gets the process noise of a foot with trust / that scale, so that it
// follows the kinematics as it slides. The prediction's own variance is in S, so when every
// foot disagrees (the IMU prediction is off) S grows with it and the feet are heard again.
#include <array>

#include "mato/core/types.hpp"
#include "mato/core/yaml.hpp"

namespace mato::estimation {

struct LegOdometryConfig {
  // Process noise densities (chosen): per sqrt(s), so the variance added per step is sigma^2 dt.
  double acceleration_noise = 0.5;   // m/s^2 / sqrt(Hz): IMU noise and bias on v
  double position_noise = 0.002;     // m / sqrt(s): model slack on p
  double stance_foot_noise = 0.002;  // m / sqrt(s): slip of a standing foot
  double swing_foot_noise = 2.0;     // m / sqrt(s): a foot in the air goes where it likes
  // Measurement noise (chosen): encoder and model errors through 0.4 m legs.
  double kinematic_position_noise = 0.005;  // m
  double kinematic_velocity_noise = 0.05;   // m/s (joint rate noise times leg length)
  double foot_height_noise = 0.005;         // m
  // The flat-ground assumption of the foot-height measurement; off on uneven terrain.
  bool use_foot_height = true;
  // Standing feet as spheres of foot_radius that roll without slipping (their centre moves
  // with the shank's rotation, standing_foot_base_velocity) instead of points that stand still.
  // Rolling is the better model in steady stance (10x smaller velocity error against ODE), but
  // not the default: with the slip gate it lowers the twisting jump's campaign pass rate from 96
  // to 90 % (its landing feet skid and roll at once) while the trot passes either way, ending
  // closer to its plan when rolling (docs/RESULTS.md, "The slip gate").
  bool rolling_feet = false;
  // Mahalanobis distance above which a standing foot counts as slipping (0: no gate). 3: with
  // the estimator in the loop the gate lifts the twisting jump's campaign from 92 to 96 % and
  // the trot's from 32 to 100 % (docs/RESULTS.md, "The slip gate").
  double slip_gate = 3.0;
  double ground_height = 0.0;  // m, world z of the ground under the feet
  double foot_radius = 0.0;    // m, foot frame above the ground when standing (robot YAML)
};
// A `filter` YAML mapping (docs/gateway.md); absent keys keep `defaults`.
LegOdometryConfig parse_leg_odometry_config(const YamlNode& node,
                                            const LegOdometryConfig& defaults);

class LegOdometryFilter {
 public:
  static constexpr int kStates = 6 + 3 * kNumLegs;
  using State = Eigen::Matrix<double, kStates, 1>;
  using Covariance = Eigen::Matrix<double, kStates, kStates>;
  using Legs = std::array<Vec3, kNumLegs>;
  using Trust = std::array<double, kNumLegs>;

  explicit LegOdometryFilter(LegOdometryConfig config);

  // Starts from a known base position and velocity and foot positions (world), with standard
  // deviations `position_sigma` on p and the feet and `velocity_sigma` on v.
  void reset(const Vec3& position, const Vec3& velocity, const Legs& feet,
             double position_sigma = 0.01, double velocity_sigma = 0.1);

  void predict(const Vec3& acceleration_world, double dt, const Trust& trust);
  // foot_offsets: R r_i (world-aligned base-to-foot vectors); leg_velocities: the base velocity
  // each leg implies if its foot stands still.
  void correct(const Legs& foot_offsets, const Legs& leg_velocities, const Trust& trust);
  // The variance scale the last correct() gave each foot's velocity (1: not slipping).
  const std::array<double, kNumLegs>& slip_scale() const { return slip_scale_; }

  auto position() const { return x_.segment<3>(0); }
  auto velocity() const { return x_.segment<3>(3); }
  Vec3 foot(int leg) const { return x_.segment<3>(6 + 3 * leg); }
  const State& state() const { return x_; }
  const Covariance& covariance() const { return P_; }
  const LegOdometryConfig& config() const { return config_; }

 private:
  LegOdometryConfig config_;
  State x_ = State::Zero();
  Covariance P_ = Covariance::Identity();
  std::array<double, kNumLegs> slip_scale_{1.0, 1.0, 1.0, 1.0};
};

}  // namespace mato::estimation
