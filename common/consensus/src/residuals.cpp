#include "mato/consensus/residuals.hpp"

#include "mato/core/error.hpp"
#include "mato/model/algorithms.hpp"

namespace mato::consensus {

motion::ConsensusResiduals residuals(const CenStep& cen, const WbdStep& wbd) {
  ensure(!cen.trajectory.empty() && !wbd.trajectory.empty(),
         "consensus residuals: the {} trajectory is empty", cen.trajectory.empty() ? "CEN" : "WBD");
  return motion::consensus_residuals(cen.trajectory, wbd.trajectory);
}

double inertia_residual(const centroidal::CentroidalTrajectory& cen, const motion::Trajectory& wbd,
                        const model::Robot& robot) {
  ensure(cen.knots.size() == wbd.knots.size(),
         "inertia residual: {} CEN knots against {} whole-body knots", cen.knots.size(),
         wbd.knots.size());
  model::Data data(robot.model);
  double sum = 0.0;
  for (std::size_t k = 0; k < cen.knots.size(); ++k) {
    const VecX q = wbd.knots[k].q;
    sum += (cen.knots[k].inertia - model::composite_inertia_at_com(robot.model, data, q)).norm();
  }
  return sum;
}

motion::ConsensusResiduals iteration_residuals(const CenStep& cen, const motion::Trajectory& wbd,
                                               const model::Robot& robot) {
  motion::ConsensusResiduals r = motion::consensus_residuals(cen.trajectory, wbd);
  r.inertia = inertia_residual(cen.result.trajectory, wbd, robot);
  return r;
}

}  // namespace mato::consensus
