#pragma once
// The machinery behind validate(): walks a sample keeping the path to the current field
// ("Trajectory.knots[12].base.orientation") and records the first problem found. The path is
// only formatted when something is wrong, so checking a valid 1 kHz sample costs no
// allocation.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "mato/dds/messages.hpp"
#include "mato/dds/validate.hpp"

namespace mato::dds::detail {

class Validator {
 public:
  explicit Validator(std::string_view root) : root_(root) { path_.reserve(8); }

  bool ok() const { return !error_; }
  std::optional<std::string> result() && { return std::move(error_); }

  // Scoped descent into a field or an element; the path shrinks again at the end of scope.
  class Scope {
   public:
    Scope(Validator& v, std::string_view name, std::int64_t index) : v_(v) {
      v_.path_.push_back({name, index});
    }
    ~Scope() { v_.path_.pop_back(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Validator& v_;
  };
  Scope field(std::string_view name) { return Scope(*this, name, -1); }
  Scope element(std::string_view name, std::size_t index) {
    return Scope(*this, name, static_cast<std::int64_t>(index));
  }

  // "<path>.<name> <message>" (name may be empty: the current path itself).
  template <typename... Args>
  void fail(std::string_view name, fmt::format_string<Args...> format, Args&&... args) {
    if (error_) return;
    error_ = where(name) + " " + fmt::format(format, std::forward<Args>(args)...);
  }

  void finite(std::string_view name, double value) {
    if (!std::isfinite(value))
      fail(name, "is {}", std::isnan(value) ? "NaN" : (value > 0 ? "+Inf" : "-Inf"));
  }
  template <std::size_t N> void finite(std::string_view name, const double (&values)[N]) {
    for (std::size_t i = 0; i < N && ok(); ++i) {
      if (!std::isfinite(values[i])) {
        auto scope = element(name, i);
        finite("", values[i]);
      }
    }
  }
  void non_negative(std::string_view name, double value) {
    finite(name, value);
    if (ok() && value < 0.0) fail(name, "= {} is negative", value);
  }
  template <std::size_t N> void non_negative(std::string_view name, const double (&values)[N]) {
    for (std::size_t i = 0; i < N && ok(); ++i) {
      if (!(values[i] >= 0.0) || !std::isfinite(values[i])) {
        auto scope = element(name, i);
        non_negative("", values[i]);
      }
    }
  }
  void positive(std::string_view name, double value) {
    finite(name, value);
    if (ok() && !(value > 0.0)) fail(name, "= {} must be positive", value);
  }
  // Every entry finite and |x| <= limit.
  template <std::size_t N>
  void bounded(std::string_view name, const double (&values)[N], double limit) {
    finite(name, values);
    for (std::size_t i = 0; i < N && ok(); ++i) {
      if (std::abs(values[i]) > limit) {
        auto scope = element(name, i);
        fail("", "= {} is beyond +-{}", values[i], limit);
      }
    }
  }
  void in_range(std::string_view name, double value, double lo, double hi) {
    finite(name, value);
    if (ok() && (value < lo || value > hi)) fail(name, "= {} is outside [{}, {}]", value, lo, hi);
  }
  void unit_quaternion(std::string_view name, const double (&q)[4]) {
    finite(name, q);
    if (!ok()) return;
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::abs(norm - 1.0) > kQuaternionTolerance)
      fail(name, "has norm {}, expected a unit quaternion (x y z w)", norm);
  }
  // An unsigned number (a count, an iteration) in [lo, hi].
  void count_in(std::string_view name, std::uint64_t value, std::uint64_t lo, std::uint64_t hi) {
    if (value < lo || value > hi) fail(name, "= {} is outside [{}, {}]", value, lo, hi);
  }
  // Each named counter in [0, hi].
  void counts_at_most(std::initializer_list<std::pair<std::string_view, std::uint64_t>> counters,
                      std::uint64_t hi) {
    for (const auto& [name, value] : counters) count_in(name, value, 0, hi);
  }
  void ns_in_range(std::string_view name, std::int64_t value, std::int64_t lo, std::int64_t hi) {
    if (value < lo || value > hi) fail(name, "= {} ns is outside [{}, {}]", value, lo, hi);
  }
  void non_negative_ns(std::string_view name, std::int64_t value) {
    if (value < 0) fail(name, "= {} ns is negative", value);
  }
  void positive_ns(std::string_view name, std::int64_t value) {
    if (value <= 0) fail(name, "= {} ns must be positive", value);
  }
  // Generated enums are C enums; a value past the last enumerator cannot be meant.
  template <typename Enum> void enumerator(std::string_view name, Enum value, Enum last) {
    const auto v = static_cast<std::int64_t>(value);
    if (v < 0 || v > static_cast<std::int64_t>(last))
      fail(name, "= {} is not a valid enumerator", v);
  }
  template <std::size_t N> void terminated(std::string_view name, const char (&text)[N]) {
    if (std::memchr(text, '\0', N) == nullptr)
      fail(name, "is not NUL-terminated within {} bytes", N);
  }
  template <std::size_t N> void non_empty(std::string_view name, const char (&text)[N]) {
    terminated(name, text);
    if (ok() && text[0] == '\0') fail(name, "is empty");
  }
  template <typename Seq> void at_most(std::string_view name, const Seq& seq, std::uint32_t bound) {
    if (seq._length > bound) fail(name, "has {} elements, at most {} allowed", seq._length, bound);
    else if (seq._length > 0 && seq._buffer == nullptr)
      fail(name, "has {} elements but no buffer", seq._length);
  }

 private:
  std::string where(std::string_view name) const {
    std::string out(root_);
    for (const auto& [field, index] : path_) {
      if (index >= 0) out += fmt::format("{}{}[{}]", field.empty() ? "" : ".", field, index);
      else if (!field.empty()) out += fmt::format(".{}", field);
    }
    if (!name.empty()) out += fmt::format(".{}", name);
    return out;
  }

  struct Step {
    std::string_view name;
    std::int64_t index;  // -1 for a field
  };
  std::string_view root_;
  std::vector<Step> path_;
  std::optional<std::string> error_;
};

// Checks shared by several messages.
void check_header(Validator& v, const mato_msg_Header& header);
void check_base(Validator& v, const mato_msg_BaseState& base);
void check_joints(Validator& v, const mato_msg_JointState& joints);
// Every leg's vector finite and, with a limit, each entry within +-limit.
void check_vec3s(Validator& v, std::string_view name,
                 const mato_msg_Vec3 (&values)[mato_msg_NUM_LEGS],
                 double limit = std::numeric_limits<double>::infinity());
void check_symmetric(Validator& v, std::string_view name, const mato_msg_Mat3& m);
// Knot times strictly increasing and non-negative; `times(i)` gives knot i's time_ns.
template <typename Knots> void check_knot_times(Validator& v, const Knots& knots) {
  for (std::uint32_t i = 0; i < knots._length && v.ok(); ++i) {
    const std::int64_t t = knots._buffer[i].time_ns;
    auto scope = v.element("knots", i);
    if (i == 0) v.non_negative_ns("time_ns", t);
    else if (t <= knots._buffer[i - 1].time_ns)
      v.fail("time_ns", "= {} is not after knots[{}].time_ns = {}", t, i - 1,
             knots._buffer[i - 1].time_ns);
  }
}

}  // namespace mato::dds::detail
