#pragma once
// Table I of the paper next to ours: solve times and consensus residuals per motion, for the
// alternating (3 iterations) and hierarchical (1 iteration) runs.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mato/report/paper_values.hpp"
#include "mato/report/plan_record.hpp"

namespace mato::report {

struct TableOneRow {
  PaperTableRow paper;
  std::optional<PlanRecord> alternating, hierarchical;  // ours, when stored
};

// Markdown: per motion and variant two lines, source "measured" (ours, from the store) and
// "paper"; a column per quantity with its unit (CEN, WBD s; CoM, EE m; AM kg m^2/s; orientation
// rad and inertia kg m^2, neither in the paper), times to 0.01 s and residuals to 0.001 for both;
// "-" where a plan is missing, "failed: <reason>" where it failed. Ends with the ratio of total
// planning times.
std::string table_one_markdown(const std::vector<TableOneRow>& rows);
// The same table as an HTML <table>.
std::string table_one_html(const std::vector<TableOneRow>& rows);

// A stored plan's CEN, WBD, CoM, EE, AM, orientation and inertia cells in Table I's formats (all
// "-" without a plan; "failed: <reason>" and "-" for a failed one; "-" for an inertia residual
// not measured, in records older than it), for other tables of plans.
inline constexpr std::size_t kMeasuredCells = 7;
std::array<std::string, kMeasuredCells> measured_cells(const std::optional<PlanRecord>& record);

// Total (CEN + WBD) time of the paper's alternating runs over ours, for motions where ours is
// done; nullopt when none is.
std::optional<double> speedup_over_paper(const std::vector<TableOneRow>& rows);

}  // namespace mato::report
