#pragma once
// The paper's Table I (solve times and consensus residuals), to print next to ours.
#include <optional>
#include <span>
#include <string>

#include "mato/motion/residuals.hpp"

namespace mato::report {

struct PaperRun {
  double cen_s = 0.0, wbd_s = 0.0;  // accumulated solve times, s
  motion::ConsensusResiduals residuals;
};

struct PaperTableRow {
  std::string motion;      // mato's motion file name (deploy/motions/<motion>.yaml)
  std::string paper_name;  // the row's name in the paper
  PaperRun alternating;    // 3 iterations
  PaperRun hierarchical;   // 1 iteration
};

// The four rows of Table I, in the paper's order.
std::span<const PaperTableRow> paper_table_one();
// The row of a mato motion name (canter, parkour, zero_g_reorientation, twisting_jump).
std::optional<PaperTableRow> paper_row(const std::string& motion);

}  // namespace mato::report
