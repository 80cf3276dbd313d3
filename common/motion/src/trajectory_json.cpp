#include "mato/motion/trajectory_json.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mato/core/error.hpp"

namespace mato::motion {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "mato.trajectory";
constexpr int kVersion = 1;

template <typename Derived> json vector_to_json(const Eigen::MatrixBase<Derived>& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

json legs_to_json(const LegVectors& m) {
  json out = json::array();
  for (int leg = 0; leg < kNumLegs; ++leg) out.push_back(vector_to_json(m.col(leg)));
  return out;
}

// Reading: every failure names the source, the field and the element.
class Reader {
 public:
  Reader(const json& root, std::string source) : root_(root), source_(std::move(source)) {}

  const json& field(const std::string& key) const {
    ensure(root_.is_object(), "{}: expected a JSON object at the top level", source_);
    const auto it = root_.find(key);
    ensure(it != root_.end(), "{}: missing field '{}'", source_, key);
    return *it;
  }

  // The per-knot array of field `key`, of exactly n knots.
  const json& column(const std::string& key, std::size_t n) const {
    const json& value = field(key);
    ensure(value.is_array(), "{}: field '{}' must be an array (one entry per knot)", source_, key);
    ensure(value.size() == n, "{}: field '{}' has {} entries, expected {} (one per knot)", source_,
           key, value.size(), n);
    return value;
  }

  double number(const json& value, const std::string& where) const {
    ensure(value.is_number(), "{}: {}: expected a number, got {}", source_, where, value.dump());
    return value.get<double>();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vector(const json& value, const std::string& where) const {
    ensure(value.is_array() && value.size() == static_cast<std::size_t>(N),
           "{}: {}: expected an array of {} numbers", source_, where, N);
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i)
      out[i] = number(value[static_cast<std::size_t>(i)], fmt::format("{}[{}]", where, i));
    return out;
  }

  LegVectors legs(const json& value, const std::string& where) const {
    ensure(value.is_array() && value.size() == static_cast<std::size_t>(kNumLegs),
           "{}: {}: expected {} legs of 3 numbers", source_, where, kNumLegs);
    LegVectors out;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      out.col(leg) =
          vector<3>(value[static_cast<std::size_t>(leg)], fmt::format("{}[{}]", where, leg));
    }
    return out;
  }

  ContactSet contacts(const json& value, const std::string& where) const {
    ensure(value.is_array() && value.size() == static_cast<std::size_t>(kNumLegs),
           "{}: {}: expected {} booleans", source_, where, kNumLegs);
    ContactSet out{};
    for (std::size_t leg = 0; leg < out.size(); ++leg) {
      ensure(value[leg].is_boolean(), "{}: {}[{}]: expected true or false", source_, where, leg);
      out[leg] = value[leg].get<bool>();
    }
    return out;
  }

  std::string text(const std::string& key) const {
    const json& value = field(key);
    ensure(value.is_string(), "{}: field '{}' must be a string", source_, key);
    return value.get<std::string>();
  }

 private:
  const json& root_;
  std::string source_;
};

}  // namespace

std::string trajectory_to_json(const Trajectory& trajectory, int indent) {
  check_trajectory(trajectory);
  json time = json::array(), q = json::array(), v = json::array(), tau = json::array(),
       forces = json::array(), h = json::array(), com = json::array(), feet = json::array(),
       contacts = json::array();
  for (const TrajectoryKnot& k : trajectory.knots) {
    time.push_back(k.time);
    q.push_back(vector_to_json(k.q));
    v.push_back(vector_to_json(k.v));
    tau.push_back(vector_to_json(k.tau));
    forces.push_back(legs_to_json(k.forces));
    h.push_back(vector_to_json(k.h));
    com.push_back(vector_to_json(k.com));
    feet.push_back(legs_to_json(k.feet));
    contacts.push_back(json(std::vector<bool>(k.contacts.begin(), k.contacts.end())));
  }
  json root = {{"format", kFormat},
               {"version", kVersion},
               {"robot", trajectory.robot},
               {"motion", trajectory.motion},
               {"time", time},
               {"q", q},
               {"v", v},
               {"tau", tau},
               {"forces", forces},
               {"h", h},
               {"com", com},
               {"feet", feet},
               {"contacts", contacts}};
  return root.dump(indent);
}

Trajectory trajectory_from_json(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    fail("{}: JSON syntax error at byte {}: {}", source, e.byte, e.what());
  }
  const Reader read(root, source);
  ensure(read.text("format") == kFormat, "{}: field 'format' is '{}', expected '{}'", source,
         read.text("format"), kFormat);
  const json& version = read.field("version");
  ensure(version.is_number_integer() && version.get<int>() == kVersion,
         "{}: field 'version' is {}, this build reads version {}", source, version.dump(),
         kVersion);

  Trajectory out;
  out.robot = read.text("robot");
  out.motion = read.text("motion");
  const json& time = read.field("time");
  ensure(time.is_array(), "{}: field 'time' must be an array", source);
  const std::size_t n = time.size();
  const json& q = read.column("q", n);
  const json& v = read.column("v", n);
  const json& tau = read.column("tau", n);
  const json& forces = read.column("forces", n);
  const json& h = read.column("h", n);
  const json& com = read.column("com", n);
  const json& feet = read.column("feet", n);
  const json& contacts = read.column("contacts", n);

  out.knots.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    TrajectoryKnot& k = out.knots[i];
    const auto at = [i](const char* key) { return fmt::format("{}[{}]", key, i); };
    k.time = read.number(time[i], at("time"));
    k.q = read.vector<kConfigSize>(q[i], at("q"));
    k.v = read.vector<kVelocitySize>(v[i], at("v"));
    k.tau = read.vector<kNumJoints>(tau[i], at("tau"));
    k.forces = read.legs(forces[i], at("forces"));
    k.h = read.vector<6>(h[i], at("h"));
    k.com = read.vector<3>(com[i], at("com"));
    k.feet = read.legs(feet[i], at("feet"));
    k.contacts = read.contacts(contacts[i], at("contacts"));
  }
  try {
    check_trajectory(out);
  } catch (const Error& e) {
    fail("{}: {}", source, e.what());
  }
  return out;
}

void save_trajectory(const Trajectory& trajectory, const std::string& path) {
  const std::string text = trajectory_to_json(trajectory);
  std::ofstream out(path);
  ensure(out.good(), "{}: cannot open for writing", path);
  out << text << '\n';
  out.close();
  ensure(out.good(), "{}: write failed", path);
}

Trajectory load_trajectory(const std::string& path) {
  std::ifstream in(path);
  ensure(in.good(), "{}: cannot open file", path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return trajectory_from_json(buffer.str(), path);
}

}  // namespace mato::motion
