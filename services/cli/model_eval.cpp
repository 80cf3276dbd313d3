#include "model_eval.hpp"

#include <cmath>

#include "mato/core/error.hpp"
#include "mato/model/algorithms.hpp"

namespace mato::cli {
namespace {

VecX read_vector(const nlohmann::json& object, const char* key, Eigen::Index expected_size,
                 bool required) {
  const auto it = object.find(key);
  if (it == object.end()) {
    ensure(!required, "missing key \"{}\"", key);
    return VecX::Zero(expected_size);
  }
  ensure(it->is_array(), "\"{}\" must be an array of numbers", key);
  ensure(static_cast<Eigen::Index>(it->size()) == expected_size,
         "\"{}\" has {} entries, expected {}", key, it->size(), expected_size);
  VecX out(expected_size);
  for (Eigen::Index i = 0; i < expected_size; ++i) {
    const auto& element = (*it)[static_cast<std::size_t>(i)];
    ensure(element.is_number(), "\"{}\"[{}] is not a number", key, i);
    out[i] = element.get<double>();
    ensure(std::isfinite(out[i]), "\"{}\"[{}] is not finite", key, i);
  }
  return out;
}

nlohmann::json vector_json(const Eigen::Ref<const VecX>& x) {
  auto out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < x.size(); ++i) out.push_back(x[i]);
  return out;
}

nlohmann::json matrix_json(const Eigen::Ref<const MatX>& m) {
  auto out = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) out.push_back(vector_json(m.row(r).transpose()));
  return out;
}

}  // namespace

ModelState parse_state(const model::Model& model, const std::string& line) {
  nlohmann::json object;
  try {
    object = nlohmann::json::parse(line);
  } catch (const nlohmann::json::parse_error& e) {
    fail("not valid JSON ({})", e.what());
  }
  ensure(object.is_object(), "expected a JSON object {{\"q\": [...], \"v\": [...], \"a\": [...]}}");
  for (const auto& [key, value] : object.items()) {
    ensure(key == "q" || key == "v" || key == "a", "unknown key \"{}\" (expected q, v, a)", key);
  }
  ModelState state;
  state.q = read_vector(object, "q", model.nq, true);
  state.v = read_vector(object, "v", model.nv, false);
  state.a = read_vector(object, "a", model.nv, false);
  model::base_quaternion(model, state.q);  // throws if the quaternion is not unit
  return state;
}

nlohmann::json evaluate(const model::Model& model, model::Data& data, const ModelState& state) {
  const VecX& q = state.q;
  nlohmann::json out;
  out["joints"] = std::vector<std::string>(model.joint_names.begin() + 1, model.joint_names.end());
  out["gravity"] = vector_json(model.gravity);
  out["mass"] = model::total_mass(model);
  out["M"] = matrix_json(model::crba(model, data, q));
  out["tau"] = vector_json(model::rnea(model, data, q, state.v, state.a));
  out["A"] = matrix_json(model::centroidal_momentum_matrix(model, data, q));
  out["h"] = vector_json(model::centroidal_momentum(model, data, q, state.v));
  out["com"] = vector_json(model::center_of_mass(model, data, q));
  model::forward_kinematics(model, data, q);
  model::update_frame_placements(model, data);
  auto frames = nlohmann::json::object();
  for (std::size_t i = 0; i < model.frames.size(); ++i) {
    frames[model.frames[i].name] = vector_json(data.oMf[i].translation);
  }
  out["frames"] = std::move(frames);
  return out;
}

}  // namespace mato::cli
