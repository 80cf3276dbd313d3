#pragma once
// The whole-body reference phi_wbd^ref of Formulation 1: what the whole-body optimisation hands
// back to the centroidal one after each alternating iteration (Sec. III-C). One entry per CEN
// knot. The consensus library fills it; reference_from_trajectory builds it from a whole-body
// motion::Trajectory.
#include <vector>

#include "mato/core/types.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::centroidal {

struct CentroidalProblem;

struct ReferenceKnot {
  Vec3 com = Vec3::Zero();               // r_ref, world, m
  Vec3 linear_momentum = Vec3::Zero();   // k_ref = m dr/dt, kg m/s
  Vec3 angular_momentum = Vec3::Zero();  // l_ref about the CoM, world axes, kg m^2/s
  motion::LegVectors feet =
      motion::LegVectors::Zero();   // p_j,ref: footholds (contact points), world
  Mat3 inertia = Mat3::Identity();  // I_crb about the CoM, world axes, kg m^2
};

struct WholeBodyReference {
  std::vector<ReferenceKnot> knots;
};

// From a whole-body trajectory on the CEN knot grid: CoM and momentum as stored, I_crb of each
// knot's q (mato::model::composite_inertia_at_com), and footholds = foot-sphere centres moved
// by the foot radius against the terrain normal below them (straight down where unsupported).
WholeBodyReference reference_from_trajectory(const motion::Trajectory& trajectory,
                                             const model::Robot& robot,
                                             const motion::Terrain& terrain);

// Throws mato::Error naming the first bad knot: wrong knot count, non-finite entries, or an
// inertia that is not symmetric positive definite.
void check_reference(const WholeBodyReference& reference, const CentroidalProblem& problem);

}  // namespace mato::centroidal
