#include "report_page.hpp"

#include <unistd.h>

#include <array>
#include <ctime>
#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "version.hpp"

namespace mato::cli {
namespace {

// "model name : Intel(R) ..." of /proc/cpuinfo, or "" where there is none.
std::string processor_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "";
}

}  // namespace

ReportHeader current_report_header() {
  ReportHeader header;
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  std::array<char, 64> date{};
  std::strftime(date.data(), date.size(), "%Y-%m-%d %H:%M %Z", &local);
  header.date = date.data();
  const service::VersionInfo version = service::version_info();
  header.commit = std::string(version.commit);
  header.build_type = std::string(version.build_type);
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) != 0) host[0] = '\0';
  header.machine = host[0] ? host.data() : "unknown host";
  const std::string cpu = processor_model();
  if (!cpu.empty()) header.machine += ", " + cpu;
  header.machine += fmt::format(", {} cores", std::thread::hardware_concurrency());
  return header;
}

std::string header_markdown(const ReportHeader& h) {
  return fmt::format("Made {} from commit {} ({} build) on {}.\n", h.date, h.commit, h.build_type,
                     h.machine);
}

std::string header_html(const ReportHeader& h) {
  return fmt::format(
      "<p class=\"made\">Made {} from commit <code>{}</code> ({} build) on {}.</p>\n",
      html_escape(h.date), html_escape(h.commit), html_escape(h.build_type),
      html_escape(h.machine));
}

std::string table_markdown(const TextTable& t) {
  std::string md = "|";
  for (const auto& c : t.columns) md += " " + c + " |";
  md += "\n|";
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    md += i < t.numeric.size() && t.numeric[i] ? " ---: |" : " --- |";
  md += "\n";
  for (const auto& row : t.rows) {
    md += "|";
    for (const auto& cell : row) md += " " + cell + " |";
    md += "\n";
  }
  return md;
}

std::string table_html(const TextTable& t) {
  std::string html = "<table>\n<tr>";
  for (const auto& c : t.columns) html += "<th>" + html_escape(c) + "</th>";
  html += "</tr>\n";
  for (const auto& row : t.rows) {
    html += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) {
      const bool text = !(i < t.numeric.size() && t.numeric[i]);
      html += std::string(text ? "<td style=\"text-align:left\">" : "<td>") + html_escape(row[i]) +
              "</td>";
    }
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string text_html(const std::string& markdown) {
  std::string out;
  bool code = false;
  for (const char c : html_escape(markdown)) {
    if (c == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else {
      out += c;
    }
  }
  return code ? out + "</code>" : out;
}

}  // namespace mato::cli
