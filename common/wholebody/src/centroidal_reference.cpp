#include "mato/wholebody/centroidal_reference.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::wholebody {

void check_reference(const CentroidalReference& reference, const motion::MotionSpec& spec) {
  const int n = spec.knot_count();
  ensure(static_cast<int>(reference.knots.size()) == n,
         "centroidal reference for '{}': {} knots, the spec's grid (duration {} s, time step {} s) "
         "has {}",
         spec.name, reference.knots.size(), spec.duration, spec.options.time_step, n);
  for (int k = 0; k < n; ++k) {
    const CentroidalKnot& knot = reference.knots[static_cast<std::size_t>(k)];
    const auto where = [&](const char* field) {
      return fmt::format("centroidal reference for '{}', knot {} (t = {} s), {}", spec.name, k,
                         knot.time, field);
    };
    ensure(std::abs(knot.time - spec.knot_time(k)) <= 1e-9, "{}: expected t = {} s", where("time"),
           spec.knot_time(k));
    ensure(knot.com.allFinite(), "{} is not finite", where("com"));
    ensure(knot.momentum.allFinite(), "{} is not finite", where("momentum"));
    ensure(knot.feet.allFinite(), "{} is not finite", where("feet"));
    ensure(knot.forces.allFinite(), "{} is not finite", where("forces"));
    ensure(std::abs(knot.orientation.norm() - 1.0) <= 1e-6, "{}: quaternion norm {} is not 1",
           where("orientation"), knot.orientation.norm());
    if (knot.inertia) ensure(knot.inertia->allFinite(), "{} is not finite", where("inertia"));
    const motion::ContactSet expected = spec.contacts_at_knot(k);
    ensure(knot.contacts == expected, "{}: {} differs from the spec's schedule {}",
           where("contacts"), motion::to_string(knot.contacts), motion::to_string(expected));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!knot.contacts[static_cast<std::size_t>(leg)]) {
        ensure(knot.forces.col(leg).isZero(1e-9), "{}: swing leg {} has a force", where("forces"),
               motion::leg_name(leg));
      }
    }
  }
}

CentroidalReference reference_from_trajectory(const motion::Trajectory& trajectory) {
  CentroidalReference reference;
  reference.knots.reserve(trajectory.size());
  for (const auto& k : trajectory.knots) {
    CentroidalKnot knot;
    knot.time = k.time;
    knot.com = k.com;
    knot.momentum = k.h;
    knot.orientation = k.orientation().normalized();
    knot.feet = k.feet;
    knot.forces = k.forces;
    knot.contacts = k.contacts;
    reference.knots.push_back(knot);
  }
  return reference;
}

}  // namespace mato::wholebody
