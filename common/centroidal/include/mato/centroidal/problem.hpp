#pragma once
// The centroidal optimisation problem of one motion: what the MotionSpec asks for, on the knot
// grid, plus the few robot facts the centroidal model needs (mass, standing inertia, CoM offset,
// nominal footholds). Built once per motion; every solve of the alternating scheme reuses it.
#include <string>
#include <vector>

#include "mato/centroidal/ellipsoid.hpp"
#include "mato/core/types.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"

namespace mato::centroidal {

// What the centroidal model knows of a robot.
struct RobotFacts {
  std::string name;
  double mass = 0.0;                         // kg
  double foot_radius = 0.0;                  // m
  Mat3 standing_inertia = Mat3::Identity();  // I_crb about the CoM of the standing robot, base axes
  Vec3 standing_com = Vec3::Zero();          // its CoM in the base frame
  motion::LegVectors nominal_feet =
      motion::LegVectors::Zero();  // its footholds relative to its CoM, base frame
  motion::JointVector standing_joints = motion::JointVector::Zero();
};

// Standing configuration (the robot YAML's standing pose, level, base at the origin).
RobotFacts robot_facts(const model::Robot& robot);

// The targets a MotionSpec pose puts on one knot, with the CoM offset of the pose's joints (the
// standing joints when the pose names none): base position p maps to r = p + R(rpy) com_offset.
struct KnotTarget {
  int knot = 0;
  motion::Pose pose;
  Vec3 com_offset = Vec3::Zero();  // base frame
};

struct CentroidalProblem {
  motion::MotionSpec spec;
  RobotFacts robot;
  int knots = 0;                             // N, t_k = k * time_step, both ends included
  double time_step = 0.0;                    // s
  std::vector<motion::ContactSet> contacts;  // per knot, C_j of (3g)-(3k)
  std::vector<KnotTarget> targets;  // initial (knot 0), waypoints, final (knot N-1), by knot
  // The initial configuration q0 (initial pose, its joints or the standing joints).
  Vec3 initial_com = Vec3::Zero();           // world
  Mat3 initial_inertia = Mat3::Identity();   // I_crb(q0), world, about the CoM
  EllipsoidFit initial_ellipsoid;            // its equimomental ellipsoid; rho before any reference
  Mat3 ellipsoid_offset = Mat3::Identity();  // ellipsoid frame in the base frame at q0

  double time(int knot) const { return knot * time_step; }
  bool in_contact(int knot, int leg) const {
    return contacts[static_cast<std::size_t>(knot)][static_cast<std::size_t>(leg)];
  }
  bool ellipsoid_default() const { return spec.options.ellipsoid; }
};

// Throws mato::Error when the spec is for another robot or has fewer than two knots.
CentroidalProblem make_problem(const motion::MotionSpec& spec, const model::Robot& robot);

}  // namespace mato::centroidal
