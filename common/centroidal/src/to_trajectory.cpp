#include "mato/centroidal/to_trajectory.hpp"

#include "mato/centroidal/rotation.hpp"

namespace mato::centroidal {

Mat3 trunk_rotation(const CentroidalKnot& knot, const CentroidalProblem& problem, bool ellipsoid) {
  return ellipsoid
             ? Mat3(rotation_from_rpy(knot.ellipsoid_rpy) * problem.ellipsoid_offset.transpose())
             : rotation_from_rpy(knot.theta);
}

motion::Trajectory to_motion_trajectory(const CentroidalTrajectory& trajectory,
                                        const CentroidalProblem& problem) {
  motion::Trajectory out;
  out.robot = trajectory.robot;
  out.motion = trajectory.motion;
  const double radius = problem.robot.foot_radius;
  for (const CentroidalKnot& knot : trajectory.knots) {
    motion::TrajectoryKnot t;
    t.time = knot.time;
    const Mat3 R = trunk_rotation(knot, problem, trajectory.ellipsoid);
    const Vec3 com_arm = R * problem.robot.standing_com;  // base origin to CoM, world
    const Vec3 omega = knot.angular_velocity();
    t.q.head<3>() = knot.com - com_arm;
    t.q.segment<4>(3) = Quat(R).normalized().coeffs();
    t.q.tail<kNumJoints>() = problem.robot.standing_joints;
    t.v.head<3>() = knot.com_velocity - omega.cross(com_arm);
    t.v.segment<3>(3) = omega;
    t.forces = knot.forces;
    t.h << trajectory.mass * knot.com_velocity, knot.angular_momentum;
    t.com = knot.com;
    for (int j = 0; j < kNumLegs; ++j) {
      const Vec3 p = knot.feet.col(j);
      t.feet.col(j) = p + radius * problem.spec.terrain.normal(p.x(), p.y());
    }
    t.contacts = knot.contacts;
    out.knots.push_back(t);
  }
  return out;
}

}  // namespace mato::centroidal
