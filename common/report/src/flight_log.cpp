#include "mato/report/flight_log.hpp"

#include <charconv>
#include <fstream>
#include <map>
#include <string_view>

#include "mato/core/error.hpp"

namespace mato::report {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

class Columns {
 public:
  Columns(const std::string& path, const std::string& header) : path_(path) {
    const auto names = split(header);
    for (std::size_t i = 0; i < names.size(); ++i) index_[std::string(names[i])] = i;
  }
  std::size_t at(const std::string& name) const {
    const auto it = index_.find(name);
    if (it == index_.end()) fail("sim log '{}': no column '{}' in the header", path_, name);
    return it->second;
  }
  bool has(const std::string& name) const { return index_.count(name) > 0; }

 private:
  std::string path_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace

FlightLog load_flight_log(const std::string& path, const model::Model& model) {
  std::ifstream in(path);
  ensure(in.good(), "sim log '{}': cannot open", path);
  std::string line;
  ensure(static_cast<bool>(std::getline(in, line)), "sim log '{}': empty file", path);
  const Columns columns(path, line);

  // Where each entry of q, v comes from.
  struct Source {
    std::size_t column;
    int index;
  };
  std::vector<Source> q_sources, v_sources;
  const char* base_q[] = {"base_x", "base_y", "base_z", "base_qx", "base_qy", "base_qz", "base_qw"};
  const char* base_v[] = {"base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"};
  for (int i = 0; i < 7; ++i) q_sources.push_back({columns.at(base_q[i]), i});
  for (int i = 0; i < 6; ++i) v_sources.push_back({columns.at(base_v[i]), i});
  for (int body = 1; body < model.nbodies; ++body) {
    const std::string& joint = model.joint_names[static_cast<std::size_t>(body)];
    q_sources.push_back({columns.at("q_" + joint), model.idx_q[static_cast<std::size_t>(body)]});
    v_sources.push_back({columns.at("qd_" + joint), model.idx_v[static_cast<std::size_t>(body)]});
  }
  const std::size_t time_column = columns.at("time");
  std::array<std::size_t, kNumLegs> contact_columns{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    contact_columns[static_cast<std::size_t>(leg)] =
        columns.at("contact_" + std::string(motion::leg_name(leg)));
  }
  const bool has_forces = columns.has("force_FR_x");
  std::array<std::array<std::size_t, 3>, kNumLegs> force_columns{};
  for (int leg = 0; leg < kNumLegs && has_forces; ++leg) {
    for (int axis = 0; axis < 3; ++axis) {
      force_columns[static_cast<std::size_t>(leg)][static_cast<std::size_t>(axis)] =
          columns.at("force_" + std::string(motion::leg_name(leg)) + "_" + "xyz"[axis]);
    }
  }
  const bool has_body_contact = columns.has("body_contact");
  const std::size_t body_contact_column = has_body_contact ? columns.at("body_contact") : 0;

  FlightLog log;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const auto fields = split(line);
    auto number = [&](std::size_t column) {
      ensure(column < fields.size(), "sim log '{}' line {}: {} fields, column {} missing", path,
             line_number, fields.size(), column + 1);
      double value = 0.0;
      const std::string_view text = fields[column];
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      ensure(error == std::errc() && end == text.data() + text.size(),
             "sim log '{}' line {} column {}: '{}' is not a number", path, line_number, column + 1,
             text);
      return value;
    };
    FlightSample s;
    s.time = number(time_column);
    for (const Source& src : q_sources) s.q[src.index] = number(src.column);
    for (const Source& src : v_sources) s.v[src.index] = number(src.column);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.contacts[static_cast<std::size_t>(leg)] =
          number(contact_columns[static_cast<std::size_t>(leg)]) != 0.0;
    }
    for (int leg = 0; leg < kNumLegs && has_forces; ++leg) {
      for (int axis = 0; axis < 3; ++axis) {
        s.forces(axis, leg) =
            number(force_columns[static_cast<std::size_t>(leg)][static_cast<std::size_t>(axis)]);
      }
    }
    s.body_contact = has_body_contact && number(body_contact_column) != 0.0;
    ensure(log.samples.empty() || s.time >= log.samples.back().time,
           "sim log '{}' line {}: time {} before {}", path, line_number, s.time,
           log.samples.back().time);
    log.samples.push_back(s);
  }
  ensure(!log.samples.empty(), "sim log '{}': no samples after the header", path);
  return log;
}

}  // namespace mato::report
