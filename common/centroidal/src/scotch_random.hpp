#pragma once
namespace mato::centroidal::detail {

// Resets SCOTCH's process-wide random generator (ordering.cpp). Not thread-safe: one CEN solve
// at a time per process orders reproducibly (mato-cen plans on one thread).
void reset_scotch_random_state();

}  // namespace mato::centroidal::detail
