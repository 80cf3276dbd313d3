#include "test_support.hpp"

#include <Eigen/Dense>

#include "mato/control/orientation.hpp"

namespace mato::control::testing {

const model::Robot& mini_cheetah() {
  static const model::Robot robot =
      model::load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml");
  return robot;
}

ConfigVector standing_configuration(const model::Robot& robot, const Vec3& rpy, double height) {
  ConfigVector q = motion::neutral_configuration();
  q[2] = height > 0 ? height : robot.config.standing_base_height;
  const Quat o = quaternion_from_rpy(rpy);
  q.segment<4>(3) << o.x(), o.y(), o.z(), o.w();
  for (int j = 0; j < kNumJoints; ++j)
    q[7 + j] = robot.config.standing_joints[static_cast<std::size_t>(j)];
  return q;
}

motion::TrajectoryKnot make_knot(const model::Robot& robot, double t, const ConfigVector& q,
                                 const VelocityVector& v, const LegVectors& forces,
                                 const ContactSet& contacts) {
  model::Data data(robot.model);
  motion::TrajectoryKnot k;
  k.time = t;
  k.q = q;
  k.v = v;
  k.forces = forces;
  k.contacts = contacts;
  k.h = model::centroidal_momentum(robot.model, data, q, v);
  k.com = data.com;
  model::forward_kinematics(robot.model, data, q);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    k.feet.col(leg) =
        model::frame_placement(robot.model, data, robot.foot_frames[static_cast<std::size_t>(leg)])
            .translation;
  }
  return k;
}

LegVectors balancing_forces(const model::Robot& robot, const ConfigVector& q,
                            const ContactSet& contacts) {
  model::Data data(robot.model);
  const motion::TrajectoryKnot k =
      make_knot(robot, 0.0, q, VelocityVector::Zero(), LegVectors::Zero(), contacts);
  const double weight = -total_mass(robot.model) * robot.model.gravity.z();
  // Rows: sum fz = weight; sum (y_j - cy) fz = 0 (moment about x); sum (x_j - cx) fz = 0.
  Eigen::Matrix<double, 3, kNumLegs> M = Eigen::Matrix<double, 3, kNumLegs>::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contacts[static_cast<std::size_t>(leg)]) continue;
    M(0, leg) = 1.0;
    M(1, leg) = k.feet(1, leg) - k.com.y();
    M(2, leg) = k.feet(0, leg) - k.com.x();
  }
  const Vec3 rhs(weight, 0.0, 0.0);
  const Eigen::Vector4d fz = M.completeOrthogonalDecomposition().solve(rhs);
  LegVectors f = LegVectors::Zero();
  f.row(2) = fz.transpose();
  return f;
}

motion::Trajectory standing_trajectory(const model::Robot& robot, const ConfigVector& q,
                                       double duration, double dt) {
  motion::Trajectory traj;
  traj.robot = robot.config.robot;
  traj.motion = "stand";
  const ContactSet all{true, true, true, true};
  const LegVectors f = balancing_forces(robot, q, all);
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i <= n; ++i)
    traj.knots.push_back(make_knot(robot, i * dt, q, VelocityVector::Zero(), f, all));
  return traj;
}

Vec6 base_velocity_for_momentum(const model::Robot& robot, model::Data& data, const ConfigVector& q,
                                const Vec6& h, const JointVector& qd_j) {
  const MatX A = model::centroidal_momentum_matrix(robot.model, data, q);
  const Mat6 Ab = A.leftCols<6>();
  return Ab.fullPivLu().solve(h - A.rightCols<kNumJoints>() * qd_j);
}

motion::Trajectory ballistic_trajectory(const model::Robot& robot, const ConfigVector& q0,
                                        const Vec6& h0, const JointMotion& joints, double duration,
                                        double dt, int substeps) {
  motion::Trajectory traj;
  traj.robot = robot.config.robot;
  traj.motion = "ballistic";
  model::Data data(robot.model);
  const double m = total_mass(robot.model);
  const auto momentum = [&](double t) {
    Vec6 h = h0;
    h.head<3>() += m * robot.model.gravity * t;
    return h;
  };
  // The base state (p, quaternion) integrated with RK4; joints given.
  const auto base_rate = [&](double t, const ConfigVector& q) {
    ConfigVector qq = q;
    qq.tail<kNumJoints>() = joints.position(t);
    model::normalize(robot.model, qq);
    return base_velocity_for_momentum(robot, data, qq, momentum(t), joints.velocity(t));
  };
  const auto advance = [&](const ConfigVector& q, const Vec6& nu, double h) {
    VelocityVector v = VelocityVector::Zero();
    v.head<6>() = nu;
    return ConfigVector(model::integrate(robot.model, q, v, h));
  };
  const ContactSet none{false, false, false, false};
  ConfigVector q = q0;
  q.tail<kNumJoints>() = joints.position(0.0);
  const int n = static_cast<int>(std::lround(duration / dt));
  const double h = dt / substeps;
  for (int i = 0; i <= n; ++i) {
    const double t = i * dt;
    q.tail<kNumJoints>() = joints.position(t);
    VelocityVector v;
    v.head<6>() = base_rate(t, q);
    v.tail<kNumJoints>() = joints.velocity(t);
    traj.knots.push_back(make_knot(robot, t, q, v, LegVectors::Zero(), none));
    if (i == n) break;
    for (int s = 0; s < substeps; ++s) {
      const double ts = t + s * h;
      // RK4 on the manifold: stages evaluated at configurations advanced along each slope.
      const Vec6 k1 = base_rate(ts, q);
      const Vec6 k2 = base_rate(ts + h / 2, advance(q, k1, h / 2));
      const Vec6 k3 = base_rate(ts + h / 2, advance(q, k2, h / 2));
      const Vec6 k4 = base_rate(ts + h, advance(q, k3, h));
      q = advance(q, (k1 + 2 * k2 + 2 * k3 + k4) / 6.0, h);
    }
  }
  return traj;
}

Plan make_plan(motion::Trajectory trajectory) {
  return Plan(std::move(trajectory), mini_cheetah().config);
}

}  // namespace mato::control::testing
