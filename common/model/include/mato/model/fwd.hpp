#pragma once
// Argument types shared by the algorithm headers.
//
// Vectors are taken as Eigen::Ref so that segments of larger vectors bind without a copy
// (pass contiguous vectors: a strided expression would be copied into a temporary). The
// scalar is deduced from the Model alone (std::type_identity_t), so a VectorXd binds to a
// Model's algorithms without spelling the template argument.
#include <type_traits>

#include <Eigen/Core>

#include "mato/model/data.hpp"
#include "mato/model/model.hpp"

namespace mato::model {

template <typename S> using ConstVecRef = Eigen::Ref<const VecXT<std::type_identity_t<S>>>;
template <typename S> using VecRef = Eigen::Ref<VecXT<std::type_identity_t<S>>>;
template <typename S> using MatRef = Eigen::Ref<MatXT<std::type_identity_t<S>>>;
template <typename S> using Scalar = std::type_identity_t<S>;

// Throws mato::Error unless a vector argument has the expected size.
template <typename S>
void check_sizes(const ModelTpl<S>& model, const char* what, Eigen::Index size,
                 Eigen::Index expected) {
  ensure(size == expected, "model '{}': {} has {} entries, expected {}", model.name, what, size,
         expected);
}

}  // namespace mato::model
