#pragma once
// The equimomental ellipsoid of a whole-body trajectory: at each knot, the solid ellipsoid with
// the robot's mass and its composite rigid-body inertia I_crb(q) (Fig. 6's left panel for any
// plan, including one that came over DDS without the CEN's own ellipsoid variables).
#include <vector>

#include "mato/core/types.hpp"
#include "mato/model/model.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::report {

// Semi-axes per knot, each knot's principal axes matched to the previous knot's so that a
// semi-axis does not jump between curves when two principal moments cross.
std::vector<Vec3> equimomental_semi_axes(const motion::Trajectory& trajectory,
                                         const model::Model& model);

}  // namespace mato::report
