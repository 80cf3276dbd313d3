#pragma once
// A campaign's figures (report/campaign_figures.hpp) from its trials: the pass rate against
// each perturbation knob's drawn value, and the final yaw errors. The campaign draws them from
// its results; `mato report` draws them from a stored campaign.csv.
#include <string>
#include <utility>
#include <vector>

#include "campaign_table.hpp"
#include "mato/report/figure.hpp"

namespace mato::cli::campaign {

// The figures with their captions, file stems prefixed by `stem`; knobs no trial drew (every
// value NaN or all equal) give none.
std::vector<std::pair<report::Figure, std::string>> campaign_figures(
    const std::vector<TrialPoint>& points, const std::string& stem, const std::string& title);

}  // namespace mato::cli::campaign
