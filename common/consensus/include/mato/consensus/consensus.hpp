#pragma once
// Everything of mato::consensus: the alternating CEN-WBD scheme of the paper (Sec. III-C, Fig. 3)
// as pure computation (docs/consensus.md).
#include "mato/consensus/alternation.hpp"
#include "mato/consensus/cen_step.hpp"
#include "mato/consensus/exchange.hpp"
#include "mato/consensus/options.hpp"
#include "mato/consensus/plan.hpp"
#include "mato/consensus/plan_result.hpp"
#include "mato/consensus/residuals.hpp"
#include "mato/consensus/srbm_ik.hpp"
#include "mato/consensus/wbd_step.hpp"
