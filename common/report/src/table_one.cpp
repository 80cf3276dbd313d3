#include "mato/report/table_one.hpp"

#include <array>
#include <cmath>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace mato::report {
namespace {

// One number format for every residual and one for every time, ours and the paper's alike.
// A residual that was not measured (an old record's inertia, NaN) is "-".
std::string residual(double value) {
  return std::isfinite(value) ? fmt::format("{:.3f}", value) : "-";
}
std::string seconds(double value) { return fmt::format("{:.2f}", value); }

// The cells after motion, run and source: CEN, WBD, CoM, EE, AM, orientation, inertia.
using Cells = std::array<std::string, kMeasuredCells>;

}  // namespace

Cells measured_cells(const std::optional<PlanRecord>& record) {
  if (!record) return {"-", "-", "-", "-", "-", "-", "-"};
  if (!record->done()) {
    // The first clause of the reason fits a table cell; the plan record keeps all of it.
    std::string reason = record->reason.substr(0, record->reason.find(';'));
    if (reason.size() > 90) reason = reason.substr(0, 87) + "...";
    return {"failed: " + reason, "-", "-", "-", "-", "-", "-"};
  }
  const auto r = record->final_residuals();
  return {seconds(record->cen_seconds()),
          seconds(record->wbd_seconds()),
          residual(r.com),
          residual(r.ee),
          residual(r.am),
          residual(r.orientation),
          residual(r.inertia)};
}

namespace {

Cells paper(const PaperRun& run) {
  return {seconds(run.cen_s),
          seconds(run.wbd_s),
          residual(run.residuals.com),
          residual(run.residuals.ee),
          residual(run.residuals.am),
          "-",
          "-"};  // the paper has no orientation or inertia residual
}

struct Line {
  std::string motion, variant, source;
  Cells cells;
};

std::vector<Line> lines_of(const std::vector<TableOneRow>& rows) {
  std::vector<Line> lines;
  for (const auto& row : rows) {
    for (const auto& [variant, record, run] :
         {std::tuple{"alternating (3)", &row.alternating, &row.paper.alternating},
          std::tuple{"hierarchical (1)", &row.hierarchical, &row.paper.hierarchical}}) {
      lines.push_back({row.paper.paper_name, variant, "measured", measured_cells(*record)});
      lines.push_back({row.paper.paper_name, variant, "paper", paper(*run)});
    }
  }
  return lines;
}

constexpr std::array<const char*, 3 + kMeasuredCells> kHeader = {
    "motion",  "run",    "source",        "CEN (s)",           "WBD (s)",
    "CoM (m)", "EE (m)", "AM (kg m^2/s)", "orientation (rad)", "inertia (kg m^2)"};

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::optional<double> speedup_over_paper(const std::vector<TableOneRow>& rows) {
  double paper_total = 0.0, our_total = 0.0;
  for (const auto& row : rows) {
    if (!row.alternating || !row.alternating->done()) continue;
    paper_total += row.paper.alternating.cen_s + row.paper.alternating.wbd_s;
    our_total += row.alternating->cen_seconds() + row.alternating->wbd_seconds();
  }
  if (our_total <= 0.0) return std::nullopt;
  return paper_total / our_total;
}

std::string table_one_markdown(const std::vector<TableOneRow>& rows) {
  std::string md =
      fmt::format("| {} |\n| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
                  fmt::join(kHeader, " | "));
  for (const Line& l : lines_of(rows)) {
    md += fmt::format("| {} | {} | {} | {} |\n", l.motion, l.variant, l.source,
                      fmt::join(l.cells, " | "));
  }
  if (const auto speedup = speedup_over_paper(rows)) {
    md += fmt::format(
        "\nTotal alternating planning time: the paper's is {:.1f} times ours (motions planned here).\n",
        *speedup);
  }
  return md;
}

std::string table_one_html(const std::vector<TableOneRow>& rows) {
  std::string html = "<table>\n<tr>";
  for (const char* h : kHeader) html += fmt::format("<th>{}</th>", h);
  html += "</tr>\n";
  for (const Line& l : lines_of(rows)) {
    html += fmt::format("<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td>", l.source,
                        html_escape(l.motion), l.variant, l.source);
    for (const std::string& cell : l.cells) html += fmt::format("<td>{}</td>", html_escape(cell));
    html += "</tr>\n";
  }
  html += "</table>\n";
  if (const auto speedup = speedup_over_paper(rows)) {
    html += fmt::format(
        "<p>Total alternating planning time: the paper's is {:.1f} times ours.</p>\n", *speedup);
  }
  return html;
}

}  // namespace mato::report
