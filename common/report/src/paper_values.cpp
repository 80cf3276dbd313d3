#include "mato/report/paper_values.hpp"

#include <array>

namespace mato::report {
namespace {

// Table I of the paper (times in s; residuals CoM m, EE m summed over the legs, AM kg m^2/s).
const std::array<PaperTableRow, 4> kTableOne = {{
    {"canter", "Cantering", {36.8, 4.9, {1.3, 6.9, 9.9}}, {14.0, 3.4, {1.4, 8.3, 12.7}}},
    {"parkour", "\"Parkour\"", {213.0, 10.3, {5.2, 11.3, 42.9}}, {53.8, 7.4, {53.8, 49.7, 197.2}}},
    {"zero_g_reorientation",
     "Inertia shaping",
     {35.9, 48.1, {0.0, 12.9, 0.0}},
     {4.1, 45.8, {0.0, 290.0, 0.0}}},
    {"twisting_jump",
     "Twisting jump",
     {45.3, 5.3, {0.7, 1.5, 6.2}},
     {2.5, 2.4, {4.15, 22.1, 47.1}}},
}};

}  // namespace

std::span<const PaperTableRow> paper_table_one() { return kTableOne; }

std::optional<PaperTableRow> paper_row(const std::string& motion) {
  for (const auto& row : kTableOne) {
    if (row.motion == motion) return row;
  }
  return std::nullopt;
}

}  // namespace mato::report
