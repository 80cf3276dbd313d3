#pragma once
// Internal: the physical-validity policy for link inertias (see urdf_loader.hpp).
#include <string>

#include "mato/core/types.hpp"

namespace mato::model::detail {

// Throws mato::Error naming the source and the link unless mass > 0 and the rotational
// inertia about the CoM is symmetric positive definite with principal moments satisfying
// the triangle inequality.
void check_link_inertia(const std::string& source, const std::string& link, double mass,
                        const Mat3& inertia);

}  // namespace mato::model::detail
