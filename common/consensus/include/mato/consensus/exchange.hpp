#pragma once
// The two references the levels hand each other (Fig. 3): CEN -> WBD the centroidal reference
// phi_cen^ref that Formulation 2 tracks, WBD -> CEN the whole-body reference phi_wbd^ref
// (CoM, momentum, footholds, I_crb) that Formulation 1 tracks.
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/reference.hpp"
#include "mato/centroidal/solution.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/wholebody/centroidal_reference.hpp"

namespace mato::consensus {

// CEN solution -> what WBD tracks: CoM, h, trunk orientation, foot-sphere centres, forces,
// contacts, and the ellipsoid inertia when CEN optimised one (trajectory.ellipsoid).
wholebody::CentroidalReference wholebody_reference(
    const centroidal::CentroidalTrajectory& trajectory,
    const centroidal::CentroidalProblem& problem);

// WBD trajectory -> what CEN tracks (centroidal::reference_from_trajectory with the spec's
// terrain): CoM, momentum, footholds and I_crb(q) per knot.
centroidal::WholeBodyReference centroidal_feedback(const motion::Trajectory& wholebody_trajectory,
                                                   const model::Robot& robot,
                                                   const motion::MotionSpec& spec);

}  // namespace mato::consensus
