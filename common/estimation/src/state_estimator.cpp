#include "mato/estimation/state_estimator.hpp"

#include <cmath>

namespace mato::estimation {

EstimatorConfig parse_estimator_config(const YamlNode& node, const EstimatorConfig& defaults) {
  node.expect_only_keys({"filter", "contact", "zero_initial_yaw", "gravity"});
  EstimatorConfig c = defaults;
  if (auto n = node.find("filter")) c.filter = parse_leg_odometry_config(*n, c.filter);
  if (auto n = node.find("contact")) c.contact = parse_contact_config(*n, c.contact);
  c.zero_initial_yaw = node.get_or("zero_initial_yaw", c.zero_initial_yaw);
  if (auto n = node.find("gravity")) {
    const std::vector<double> g = n->as_doubles(3);
    c.gravity = Vec3(g[0], g[1], g[2]);
  }
  return c;
}

StateEstimator::StateEstimator(const model::Robot& robot, EstimatorConfig config)
    : config_([&] {
        config.filter.foot_radius = robot.config.foot_radius;
        return config;
      }()),
      kinematics_(robot), contacts_(config_.contact), filter_(config_.filter) {}

void StateEstimator::reset() { estimate_.initialized = false; }

const BaseEstimate& StateEstimator::update(const JointVector& q, const JointVector& qd,
                                           const JointVector& tau, const ImuReading& imu,
                                           double dt) {
  kinematics_.update(q);
  if (!estimate_.initialized && config_.zero_initial_yaw) {
    const Mat3 r = imu.orientation.toRotationMatrix();
    yaw_correction_ = Quat(Eigen::AngleAxisd(-std::atan2(r(1, 0), r(0, 0)), Vec3::UnitZ()));
  }
  const Quat orientation = (yaw_correction_ * imu.orientation).normalized();
  const Mat3 R = orientation.toRotationMatrix();
  const Vec3 omega_world = R * imu.angular_velocity;
  contacts_.update(kinematics_, R, tau);

  LegOdometryFilter::Legs offsets, velocities;
  LegOdometryFilter::Trust trust{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    const Vec3 r_world = R * kinematics_.foot(leg);
    offsets[l] = r_world;
    velocities[l] =
        standing_foot_base_velocity(kinematics_, leg, R, omega_world, qd.segment<3>(3 * leg),
                                    config_.filter.rolling_feet ? config_.filter.foot_radius : 0.0);
    trust[l] = contacts_.trust(leg);
  }

  if (!estimate_.initialized) {
    // Feet on the ground: the base height is foot radius + ground - mean foot offset.
    double mean_z = 0.0;
    for (const Vec3& r : offsets) mean_z += r.z() / kNumLegs;
    const Vec3 p(0.0, 0.0, config_.filter.ground_height + config_.filter.foot_radius - mean_z);
    LegOdometryFilter::Legs feet;
    for (std::size_t l = 0; l < feet.size(); ++l) feet[l] = p + offsets[l];
    // The velocity the loaded legs imply (trust-weighted), zero if none is loaded.
    Vec3 v = Vec3::Zero();
    double weight = 0.0;
    for (std::size_t l = 0; l < feet.size(); ++l) {
      v += trust[l] * velocities[l];
      weight += trust[l];
    }
    filter_.reset(p, weight > 0.0 ? Vec3(v / weight) : Vec3::Zero(), feet);
    estimate_.initialized = true;
  } else {
    filter_.predict(R * imu.linear_acceleration + config_.gravity, dt, trust);
  }
  filter_.correct(offsets, velocities, trust);

  estimate_.position = filter_.position();
  estimate_.linear_velocity = filter_.velocity();
  estimate_.orientation = orientation;
  estimate_.angular_velocity = omega_world;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    estimate_.contact[l] = contacts_.contact(leg);
    estimate_.contact_trust[l] = trust[l];
    estimate_.feet[l] = filter_.foot(leg);
    estimate_.foot_forces[l] = contacts_.force(leg);
  }
  return estimate_;
}

}  // namespace mato::estimation
