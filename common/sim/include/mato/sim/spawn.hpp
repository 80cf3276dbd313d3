#pragma once
// Where a simulation starts: a motion's initial pose, standing on its terrain or dropped from
// above it.
//
// Base position and orientation come from the spec's `initial` pose (velocities too, zero if
// absent). Joints: the spec's initial joints if given; else, if it gives footholds, the joint
// angles that put each foot sphere on its foothold (foot centre = foothold + foot_radius times
// the terrain normal there), solved by Newton's method on the Model's foot Jacobians from the
// YAML standing pose; else the YAML standing pose. InAir raises the whole robot by
// drop_height with the same joint angles.
#include <array>

#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"

namespace mato::sim {

enum class SpawnMode { Standing, InAir };

struct SpawnOptions {
  SpawnMode mode = SpawnMode::Standing;
  double drop_height = 0.3;  // m, InAir only
};

struct SpawnState {
  VecX q;
  VecX v;
};

// Throws mato::Error if a foothold cannot be reached (naming the leg and the residual).
SpawnState spawn_state(const model::Robot& robot, const motion::MotionSpec& spec,
                       const SpawnOptions& options = {});

// Joint angles (in q, base untouched) that place every foot frame at `foot_centers` (world,
// column = leg), starting from the joints already in q. Throws if a leg does not converge to
// 1e-6 m or ends outside the Model's joint limits.
void solve_feet(const model::Robot& robot, VecX& q,
                const Eigen::Matrix<double, 3, kNumLegs>& foot_centers);

}  // namespace mato::sim
