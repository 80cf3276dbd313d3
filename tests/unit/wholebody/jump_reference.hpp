#pragma once
// A CEN-like reference for the 180 deg twisting jump, built by hand (no centroidal solver):
//  * CoM: from the initial stand, a cubic push-off rising `push_height` and reaching the
//    ballistic take-off speed g T_flight / 2 at lift-off, the ballistic arc, and the mirror
//    image to land back at the stand height at rest;
//  * angular momentum about z: a smooth ramp over the last `ramp` seconds of the take-off to
//    L = pi I_zz / (T_flight + ramp), held through the flight, ramped down after touchdown, so
//    that the yaw l_z / I_zz integrates to exactly pi (I_zz = I_crb of the stand);
//  * feet: the initial footholds in the take-off; in flight they ride with the body, their
//    body-frame offsets blending from those at lift-off to those of the landing footholds, which
//    are the initial ones turned by pi about the CoM;
//  * forces: m (c'' - g) shared by the stance feet, plus tangential forces giving dl_z/dt.
// Used by the twisting-jump test and the benchmark.
#include <cmath>

#include "mato/model/algorithms.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/wholebody/centroidal_reference.hpp"
#include "mato/wholebody/warm_start.hpp"

namespace mato::wholebody::test {

struct JumpShape {
  double push_height = 0.05;  // m the CoM rises during the push-off
  double ramp = 0.1;          // s of angular-momentum ramp at each end of the flight
};

inline double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

// Cubic z(t) on [0, T]: z(0) = 0, z'(0) = 0, z(T) = h, z'(T) = w. Returns z, z', z''.
inline Eigen::Vector3d push_cubic(double t, double T, double h, double w) {
  // z = a t^2 + b t^3
  const double b = (w * T - 2.0 * h) / (T * T * T);
  const double a = (h - b * T * T * T) / (T * T);
  return {a * t * t + b * t * t * t, 2.0 * a * t + 3.0 * b * t * t, 2.0 * a + 6.0 * b * t};
}

inline CentroidalReference twisting_jump_reference(const model::Robot& robot,
                                                   const motion::MotionSpec& spec,
                                                   JumpShape shape = {}) {
  model::Model m = robot.model;
  m.gravity = spec.gravity;
  model::Data data(m);
  const VecX x0 = initial_state(robot, spec);
  const VecX q0 = x0.head(m.nq);
  const double mass = model::total_mass(m);
  const Vec3 c0 = model::center_of_mass(m, data, q0);
  const double izz = model::composite_inertia_at_com(m, data, q0)(2, 2);
  motion::LegVectors feet0;
  model::forward_kinematics(m, data, q0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    feet0.col(leg) = model::frame_placement(m, data, robot.foot_frames[leg]).translation;
  }
  const auto phases = spec.contacts.phases();
  const double t_lift = phases.at(0).end;
  const double t_land = phases.at(1).end;
  const double T = spec.duration;
  const double flight = t_land - t_lift;
  const double g = -spec.gravity.z();
  const double w_lift = 0.5 * g * flight;
  const double L = M_PI * izz / (flight + shape.ramp);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix();

  auto vertical = [&](double t) -> Eigen::Vector3d {  // z - c0.z, z', z''
    if (t <= t_lift) return push_cubic(t, t_lift, shape.push_height, w_lift);
    if (t >= t_land) {
      const Eigen::Vector3d z = push_cubic(T - t, T - t_land, shape.push_height, w_lift);
      return {z[0], -z[1], z[2]};
    }
    const double s = t - t_lift;
    return {shape.push_height + w_lift * s - 0.5 * g * s * s, w_lift - g * s, -g};
  };
  // l_z(t), dl_z/dt and the yaw (integral of l_z / I_zz) in closed form.
  auto ramp_integral = [&](double s) {  // integral of smoothstep over [0, s], s in [0, 1]
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s - 0.5 * s * s * s * s;
  };
  auto spin = [&](double t) -> Eigen::Vector3d {  // l_z, dl_z/dt, yaw
    const double up0 = t_lift - shape.ramp;
    const double down1 = t_land + shape.ramp;
    double l = 0.0, dl = 0.0, area = 0.0;  // area = integral of l_z / L
    if (t < up0) {
      area = 0.0;
    } else if (t < t_lift) {
      const double s = (t - up0) / shape.ramp;
      l = L * smoothstep(s);
      dl = L * 6.0 * s * (1.0 - s) / shape.ramp;
      area = shape.ramp * ramp_integral(s);
    } else if (t < t_land) {
      l = L;
      area = 0.5 * shape.ramp + (t - t_lift);
    } else if (t < down1) {
      const double s = (t - t_land) / shape.ramp;
      l = L * (1.0 - smoothstep(s));
      dl = -L * 6.0 * s * (1.0 - s) / shape.ramp;
      area = 0.5 * shape.ramp + flight + shape.ramp * (s - ramp_integral(s));
    } else {
      area = shape.ramp + flight;
    }
    return {l, dl, L * area / izz};
  };

  CentroidalReference ref;
  const int n = spec.knot_count();
  // Feet offsets in the yaw frame at lift-off and at touchdown.
  const Vec3 c_lift = c0 + Vec3(0, 0, vertical(t_lift)[0]);
  const Vec3 c_land = c0 + Vec3(0, 0, vertical(t_land)[0]);
  const Eigen::Matrix3d r_lift =
      Eigen::AngleAxisd(spin(t_lift)[2], Vec3::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d r_land =
      Eigen::AngleAxisd(spin(t_land)[2], Vec3::UnitZ()).toRotationMatrix();
  motion::LegVectors landing;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 d = feet0.col(leg) - c0;
    landing.col(leg) = c0 + Vec3((turn * d).x(), (turn * d).y(), d.z());
  }
  for (int k = 0; k < n; ++k) {
    const double t = spec.knot_time(k);
    CentroidalKnot knot;
    knot.time = t;
    knot.contacts = spec.contacts_at_knot(k);
    const Eigen::Vector3d z = vertical(t);
    const Eigen::Vector3d s = spin(t);
    knot.com = c0 + Vec3(0, 0, z[0]);
    knot.momentum << 0.0, 0.0, mass * z[1], 0.0, 0.0, s[0];
    knot.orientation = Quat(Eigen::AngleAxisd(s[2], Vec3::UnitZ()));
    const Eigen::Matrix3d yaw = knot.orientation.toRotationMatrix();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (t < t_lift) {
        knot.feet.col(leg) = feet0.col(leg);
      } else if (t >= t_land) {
        knot.feet.col(leg) = landing.col(leg);
      } else {
        const Vec3 off_lift = r_lift.transpose() * (feet0.col(leg) - c_lift);
        const Vec3 off_land = r_land.transpose() * (landing.col(leg) - c_land);
        const double b = smoothstep((t - t_lift) / flight);
        knot.feet.col(leg) = knot.com + yaw * ((1.0 - b) * off_lift + b * off_land);
      }
    }
    const int n_stance = motion::count(knot.contacts);
    if (n_stance > 0) {
      const Vec3 total = mass * (Vec3(0, 0, z[2]) - spec.gravity);
      double arm2 = 0.0;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (knot.contacts[leg]) arm2 += (knot.feet.col(leg) - knot.com).head<2>().squaredNorm();
      }
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!knot.contacts[leg]) continue;
        Vec3 arm = knot.feet.col(leg) - knot.com;
        arm.z() = 0.0;
        knot.forces.col(leg) = total / n_stance + (s[1] / arm2) * Vec3::UnitZ().cross(arm);
      }
    }
    ref.knots.push_back(knot);
  }
  return ref;
}

}  // namespace mato::wholebody::test
