#pragma once
// A centroidal solution as a mato::motion::Trajectory, for the fields that apply: base pose
// from the CoM and the trunk orientation (theta, or gamma with the ellipsoid), base velocities
// of a rigid body, contact forces, momentum h = [m dr/dt; l], CoM, foot-sphere centres (the
// footholds moved out by the foot radius along the terrain normal), contact flags. CEN knows no
// joints: q holds the robot's standing joints, joint rates and torques are zero.
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/solution.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::centroidal {

motion::Trajectory to_motion_trajectory(const CentroidalTrajectory& trajectory,
                                        const CentroidalProblem& problem);

// The trunk orientation of a knot: R(theta), or R(gamma) offset^T with the ellipsoid.
Mat3 trunk_rotation(const CentroidalKnot& knot, const CentroidalProblem& problem, bool ellipsoid);

}  // namespace mato::centroidal
