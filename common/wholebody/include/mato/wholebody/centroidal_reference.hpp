#pragma once
// What the whole-body optimisation tracks (phi_cen^ref of Formulation 2): one knot per time step
// of the motion, as the centroidal optimisation (CEN) produces it. The consensus library fills
// it from a CEN solution; tests build one by hand.
#include <optional>
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::wholebody {

struct CentroidalKnot {
  double time = 0.0;                    // s, = k * time_step
  Vec3 com = Vec3::Zero();              // r, world, m
  Vec6 momentum = Vec6::Zero();         // h = [k (m dr/dt); l about the CoM], world
  Quat orientation = Quat::Identity();  // base orientation (CEN's theta), world
  motion::LegVectors feet = motion::LegVectors::Zero();    // foot-frame origins (the foot-sphere
                                                           // centres, as in motion::Trajectory), m
  motion::LegVectors forces = motion::LegVectors::Zero();  // contact forces on the feet, world, N
  motion::ContactSet contacts{};                           // stance flags
  std::optional<Mat3> inertia;                             // CEN's ellipsoid inertia (world, about
                                                           // the CoM) when it optimised one
};

struct CentroidalReference {
  std::vector<CentroidalKnot> knots;  // knot k at time k * time_step, k = 0 .. N
};

// Throws mato::Error naming the first bad knot and field: knot count or times that do not match
// the spec's grid, contact flags that differ from the spec's schedule, non-finite numbers, a
// non-unit orientation, forces on a swing foot.
void check_reference(const CentroidalReference& reference, const motion::MotionSpec& spec);

// A reference from a trajectory on the same grid (e.g. a CEN solution written as a Trajectory):
// com, h, feet, forces, contacts and the base orientation of q.
CentroidalReference reference_from_trajectory(const motion::Trajectory& trajectory);

}  // namespace mato::wholebody
