#include "sim_log_forces.hpp"

#include <charconv>
#include <fstream>
#include <string_view>

#include "mato/core/error.hpp"

namespace mato::cli {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::size_t column_of(const std::vector<std::string_view>& header, const std::string& name, const std::string& path) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  fail("sim log '{}': no column '{}' in the header", path, name);
}

}  // namespace

std::vector<ForceSample> load_foot_forces(const std::string& path) {
  std::ifstream in(path);
  ensure(in.good(), "sim log '{}': cannot open", path);
  std::string header_line;
  ensure(static_cast<bool>(std::getline(in, header_line)), "sim log '{}': empty file", path);
  const auto header = split(header_line);
  const std::size_t time_column = column_of(header, "time", path);
  std::array<std::array<std::size_t, 3>, kNumLegs> force_columns{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int axis = 0; axis < 3; ++axis) {
      const std::string name = "force_" + std::string(motion::leg_name(leg)) + "_" + "xyz"[axis];
      force_columns[static_cast<std::size_t>(leg)][static_cast<std::size_t>(axis)] = column_of(header, name, path);
    }
  }
  std::vector<ForceSample> samples;
  std::string line;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const auto fields = split(line);
    auto number = [&](std::size_t column) {
      ensure(column < fields.size(), "sim log '{}' line {}: {} fields, column {} missing", path, line_number,
             fields.size(), column + 1);
      double value = 0.0;
      const std::string_view text = fields[column];
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      ensure(error == std::errc() && end == text.data() + text.size(),
             "sim log '{}' line {} column {}: '{}' is not a number", path, line_number, column + 1, text);
      return value;
    };
    ForceSample s;
    s.time = number(time_column);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int axis = 0; axis < 3; ++axis) {
        s.forces(axis, leg) = number(force_columns[static_cast<std::size_t>(leg)][static_cast<std::size_t>(axis)]);
      }
    }
    samples.push_back(s);
  }
  return samples;
}

}  // namespace mato::cli
