#pragma once
// Starting points of a solve (issue item 5). The NLP projects them onto its bounds.
#include "mato/centroidal/options.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/reference.hpp"
#include "mato/centroidal/solution.hpp"

namespace mato::centroidal {

// From the spec alone: base poses interpolated between the initial, intermediate and final
// targets (a ballistic arc through each flight phase), footholds under the nominal hips of the
// pose at the middle of each stance phase (or where the spec puts them), swing feet
// interpolated between footholds, forces sharing the weight among the stance feet, momentum
// from the constant inertia; in stance the CoM is moved over the feet so that they start inside
// their kinematic boxes. `ellipsoid`: also e (the initial ellipsoid) and gamma (following
// the trunk); with the ellipsoid and no contact at all, theta stays at its start (no torque).
// `box_half_extent`: the kinematic box of the solve (the CoM is kept over the stance feet).
CentroidalTrajectory guess_from_spec(
    const CentroidalProblem& problem, bool ellipsoid,
    const Vec3& box_half_extent = ConstraintSettings{}.box_half_extent);

// The spec guess with the whole-body reference's CoM, momentum and footholds, forces from the
// reference's momentum rate, and (ellipsoid) e and gamma fitted to its CRB inertia.
CentroidalTrajectory guess_from_reference(
    const CentroidalProblem& problem, const WholeBodyReference& reference, bool ellipsoid,
    const Vec3& box_half_extent = ConstraintSettings{}.box_half_extent);

}  // namespace mato::centroidal
