#include "mato/estimation/leg_odometry_filter.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "mato/core/error.hpp"

namespace mato::estimation {
namespace {

constexpr int kN = LegOdometryFilter::kStates;
constexpr int kMaxMeasurements = 7 * kNumLegs;  // 3 offset + 3 velocity + 1 height per leg

// Measurement-sized matrices with a fixed upper bound: no allocation in the loop.
using MeasVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeasurements, 1>;
using MeasJacobian = Eigen::Matrix<double, Eigen::Dynamic, kN, 0, kMaxMeasurements, kN>;
using MeasSquare =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeasurements, kMaxMeasurements>;
using Gain = Eigen::Matrix<double, kN, Eigen::Dynamic, 0, kN, kMaxMeasurements>;

// The variance scale of a standing foot's velocity measurement: 1 up to the gate, then
// exp((d^2 - gate^2) / gate^2) for a Mahalanobis distance d (continuous at the gate; a foot at
// twice the gate weighs e^-3 of a good one), capped so that the variance stays finite.
double slip_variance_scale(const Vec3& innovation, const Mat3& innovation_covariance, double gate) {
  if (!(gate > 0.0)) return 1.0;
  const double d2 = innovation.dot(Eigen::LDLT<Mat3>(innovation_covariance).solve(innovation));
  const double excess = (d2 - gate * gate) / (gate * gate);
  if (!(excess > 0.0)) return 1.0;
  constexpr double kMaxScale = 1e8;
  return std::min(std::exp(excess), kMaxScale);
}

}  // namespace

LegOdometryConfig parse_leg_odometry_config(const YamlNode& node,
                                            const LegOdometryConfig& defaults) {
  node.expect_only_keys({"acceleration_noise", "position_noise", "stance_foot_noise",
                         "swing_foot_noise", "kinematic_position_noise", "kinematic_velocity_noise",
                         "foot_height_noise", "use_foot_height", "ground_height", "rolling_feet",
                         "slip_gate"});
  LegOdometryConfig c = defaults;
  auto positive = [&](const char* key, double& value) {
    value = node.get_or(key, value);
    if (!(value > 0.0)) node[key].fail_here("must be positive, got {}", value);
  };
  positive("acceleration_noise", c.acceleration_noise);
  positive("position_noise", c.position_noise);
  positive("stance_foot_noise", c.stance_foot_noise);
  positive("swing_foot_noise", c.swing_foot_noise);
  positive("kinematic_position_noise", c.kinematic_position_noise);
  positive("kinematic_velocity_noise", c.kinematic_velocity_noise);
  positive("foot_height_noise", c.foot_height_noise);
  c.use_foot_height = node.get_or("use_foot_height", c.use_foot_height);
  c.rolling_feet = node.get_or("rolling_feet", c.rolling_feet);
  c.ground_height = node.get_or("ground_height", c.ground_height);
  c.slip_gate = node.get_or("slip_gate", c.slip_gate);
  if (!(c.slip_gate >= 0.0))
    node["slip_gate"].fail_here("must be >= 0 (0: no gate), got {}", c.slip_gate);
  return c;
}

LegOdometryFilter::LegOdometryFilter(LegOdometryConfig config) : config_(config) {
  Legs feet;
  feet.fill(Vec3::Zero());
  reset(Vec3::Zero(), Vec3::Zero(), feet);
}

void LegOdometryFilter::reset(const Vec3& position, const Vec3& velocity, const Legs& feet,
                              double position_sigma, double velocity_sigma) {
  x_.segment<3>(0) = position;
  x_.segment<3>(3) = velocity;
  for (int leg = 0; leg < kNumLegs; ++leg)
    x_.segment<3>(6 + 3 * leg) = feet[static_cast<std::size_t>(leg)];
  slip_scale_.fill(1.0);
  P_.setZero();
  P_.diagonal().setConstant(position_sigma * position_sigma);
  P_.diagonal().segment<3>(3).setConstant(velocity_sigma * velocity_sigma);
}

void LegOdometryFilter::predict(const Vec3& acceleration_world, double dt, const Trust& trust) {
  ensure(dt > 0.0, "LegOdometryFilter::predict: dt must be positive, got {}", dt);
  x_.segment<3>(0) += dt * x_.segment<3>(3) + 0.5 * dt * dt * acceleration_world;
  x_.segment<3>(3) += dt * acceleration_world;
  // P <- F P F^T with F = I + dt E, E mapping v into p: only the p rows and columns change.
  const Eigen::Matrix<double, 3, kN> v_rows = P_.block<3, kN>(3, 0);
  P_.block<3, kN>(0, 0) += dt * v_rows;
  const Eigen::Matrix<double, kN, 3> v_cols = P_.block<kN, 3>(0, 3);
  P_.block<kN, 3>(0, 0) += dt * v_cols;
  const LegOdometryConfig& c = config_;
  P_.diagonal().segment<3>(0).array() += c.position_noise * c.position_noise * dt;
  P_.diagonal().segment<3>(3).array() += c.acceleration_noise * c.acceleration_noise * dt;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // A foot the last correction found slipping counts as less trusted until the next.
    const auto l = static_cast<std::size_t>(leg);
    const double t = trust[l] / slip_scale_[l];
    const double sigma2 = c.stance_foot_noise * c.stance_foot_noise +
                          (1.0 - t) * c.swing_foot_noise * c.swing_foot_noise;
    P_.diagonal().segment<3>(6 + 3 * leg).array() += sigma2 * dt;
  }
}

void LegOdometryFilter::correct(const Legs& foot_offsets, const Legs& leg_velocities,
                                const Trust& trust) {
  const LegOdometryConfig& c = config_;
  int stance = 0;
  for (double t : trust) stance += t > 0.0 ? 1 : 0;
  const int m = 3 * kNumLegs + stance * (c.use_foot_height ? 4 : 3);
  MeasJacobian H = MeasJacobian::Zero(m, kN);
  MeasVector z(m), r(m);
  int row = 0;
  // Every foot: its offset from the base (a swing foot follows it through its process noise).
  for (int leg = 0; leg < kNumLegs; ++leg, row += 3) {
    H.block<3, 3>(row, 0) = -Mat3::Identity();
    H.block<3, 3>(row, 6 + 3 * leg) = Mat3::Identity();
    z.segment<3>(row) = foot_offsets[static_cast<std::size_t>(leg)];
    r.segment<3>(row).setConstant(c.kinematic_position_noise * c.kinematic_position_noise);
  }
  // Feet with some trust: the base velocity they imply and their height on the ground, both
  // weighted down for a foot whose velocity says it slips.
  const double velocity_variance = c.kinematic_velocity_noise * c.kinematic_velocity_noise;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    const double t = trust[l];
    slip_scale_[l] = 1.0;
    if (!(t > 0.0)) continue;
    const Mat3 S = P_.block<3, 3>(3, 3) + (velocity_variance / t) * Mat3::Identity();
    slip_scale_[l] = slip_variance_scale(leg_velocities[l] - x_.segment<3>(3), S, c.slip_gate);
    H.block<3, 3>(row, 3) = Mat3::Identity();
    z.segment<3>(row) = leg_velocities[l];
    r.segment<3>(row).setConstant(velocity_variance * slip_scale_[l] / t);
    row += 3;
    if (c.use_foot_height) {
      H(row, 6 + 3 * leg + 2) = 1.0;
      z[row] = c.ground_height + c.foot_radius;
      r[row] = c.foot_height_noise * c.foot_height_noise * slip_scale_[l] / t;
      row += 1;
    }
  }
  const MeasVector innovation = z - H * x_;
  const MeasJacobian HP = H * P_;
  MeasSquare S = HP * H.transpose();
  S.diagonal() += r;
  const Gain K = Eigen::LDLT<MeasSquare>(S).solve(HP).transpose();
  x_ += K * innovation;
  // Joseph form keeps P symmetric positive definite whatever the gain's rounding.
  const Covariance IKH = Covariance::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * r.asDiagonal() * K.transpose();
}

}  // namespace mato::estimation
