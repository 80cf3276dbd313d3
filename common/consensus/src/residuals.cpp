#include "mato/consensus/residuals.hpp"

#include "mato/core/error.hpp"

namespace mato::consensus {

motion::ConsensusResiduals residuals(const CenStep& cen, const WbdStep& wbd) {
  ensure(!cen.trajectory.empty() && !wbd.trajectory.empty(),
         "consensus residuals: the {} trajectory is empty", cen.trajectory.empty() ? "CEN" : "WBD");
  return motion::consensus_residuals(cen.trajectory, wbd.trajectory);
}

}  // namespace mato::consensus
