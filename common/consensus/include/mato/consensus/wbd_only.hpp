#pragma once
// Fig. 4's "only WBD optimization" with its whole-body solve as a parameter, as alternate() has
// it: in this process for plan(), on a mato-wbd worker for mato-cen.
#include <atomic>

#include "mato/centroidal/options.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/consensus/alternation.hpp"
#include "mato/consensus/plan_result.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::consensus {

// No CEN solve: one whole-body solve (iteration 1, not continued) tracks the spec's seed
// (centroidal::guess_from_spec, with `centroidal`'s limits and ellipsoid choice). The record's
// CEN half is the seed (0 Ipopt iterations) and its residuals compare the WBD with the seed;
// result.centroidal stays empty (no CEN solution, so no semi-axes). `cancel` (may be null) is
// read before the solve; the level stops its own solve. A level exception fails the plan.
PlanResult wbd_only(const centroidal::CentroidalProblem& problem, const model::Robot& robot,
                    const centroidal::CentroidalOptions& centroidal, WholeBodyLevel& wholebody,
                    const ProgressCallback& progress = {},
                    const std::atomic<bool>* cancel = nullptr);

}  // namespace mato::consensus
