#include "planner_choice.hpp"

#include <cstring>

#include "mato/core/error.hpp"

namespace mato::service {

namespace {

template <std::size_t N> std::string text(const char (&field)[N], const char* name) {
  ensure(std::memchr(field, '\0', N) != nullptr, "PlanRequest.{} is not terminated", name);
  return std::string(field);
}

template <typename Parse> auto parsed(const std::string& value, const char* name, Parse parse) {
  try {
    return parse(value);
  } catch (const std::exception& e) {
    fail("PlanRequest.{}: {}", name, e.what());
  }
}

template <std::size_t N> void write(char (&field)[N], const std::string& value) {
  ensure(value.size() < N, "PlanRequest: '{}' does not fit {} bytes", value, N - 1);
  std::memset(field, 0, N);
  std::memcpy(field, value.data(), value.size());
}

}  // namespace

PlannerChoice planner_choice(const std::string& planner_kind, const std::string& weights) {
  PlannerChoice c;
  if (!planner_kind.empty())
    c.planner = parsed(planner_kind, "planner_kind", consensus::planner_kind_from_string);
  if (!weights.empty())
    c.weights = parsed(weights, "weights", consensus::weight_policy_from_string);
  return c;
}

PlannerChoice planner_choice(const mato_msg_PlanRequest& msg) {
  return planner_choice(text(msg.planner_kind, "planner_kind"), text(msg.weights, "weights"));
}

void set_planner_choice(mato_msg_PlanRequest& msg, const PlannerChoice& choice) {
  const PlannerChoice defaults;
  write(msg.planner_kind,
        choice.planner == defaults.planner ? "" : consensus::to_string(choice.planner));
  write(msg.weights,
        choice.weights == defaults.weights ? "" : consensus::to_string(choice.weights));
}

}  // namespace mato::service
