#include "mato/consensus/exchange.hpp"

#include "mato/centroidal/to_trajectory.hpp"

namespace mato::consensus {

wholebody::CentroidalReference wholebody_reference(
    const centroidal::CentroidalTrajectory& trajectory,
    const centroidal::CentroidalProblem& problem) {
  wholebody::CentroidalReference reference =
      wholebody::reference_from_trajectory(centroidal::to_motion_trajectory(trajectory, problem));
  for (std::size_t k = 0; k < reference.knots.size(); ++k) {
    wholebody::CentroidalKnot& knot = reference.knots[k];
    // Ipopt leaves swing forces at its bound up to round-off; WBD wants them exactly zero.
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (!knot.contacts[static_cast<std::size_t>(leg)]) knot.forces.col(leg).setZero();
    if (trajectory.ellipsoid) knot.inertia = trajectory.knots[k].inertia;
  }
  return reference;
}

centroidal::WholeBodyReference centroidal_feedback(const motion::Trajectory& wholebody_trajectory,
                                                   const model::Robot& robot,
                                                   const motion::MotionSpec& spec) {
  return centroidal::reference_from_trajectory(wholebody_trajectory, robot, spec.terrain);
}

}  // namespace mato::consensus
