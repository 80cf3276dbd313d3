#pragma once
// What `mato model --eval` computes for one state: the model's dynamics quantities as JSON.
#include <string>

#include <nlohmann/json.hpp>

#include "mato/model/data.hpp"
#include "mato/model/model.hpp"

namespace mato::cli {

struct ModelState {
  VecX q;  // nq: [p, quaternion x y z w, joints]
  VecX v;  // nv: [world linear, world angular, joint rates]; zero if absent
  VecX a;  // nv: dv/dt; zero if absent
};

// Parses one input line {"q": [...], "v": [...], "a": [...]}. Throws mato::Error naming the
// offending key or element (sizes, non-numbers, unknown keys, a quaternion that is not unit).
ModelState parse_state(const model::Model& model, const std::string& line);

// {"joints", "gravity", "mass", "M", "tau", "A", "h", "com", "frames"} at the state:
// M = crba, tau = rnea without contacts, A = centroidal momentum matrix, h = centroidal momentum
// [linear; angular] about the CoM, frames = world position of every link/frame by name.
nlohmann::json evaluate(const model::Model& model, model::Data& data, const ModelState& state);

}  // namespace mato::cli
