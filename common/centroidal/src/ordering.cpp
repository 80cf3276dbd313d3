#include "mato/centroidal/ordering.hpp"

// scotch.h needs FILE and the fixed-width integers declared before it.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <scotch.h>

#include "scotch_random.hpp"

namespace mato::centroidal {

void run_scotch_on_one_thread() { ::setenv("SCOTCH_PTHREAD_NUMBER", "1", 1); }

bool scotch_runs_on_one_thread() {
  const char* threads = std::getenv("SCOTCH_PTHREAD_NUMBER");
  return threads != nullptr && std::strcmp(threads, "1") == 0;
}

namespace detail {

// The same library MUMPS calls (Debian's MUMPS links libscotch dynamically), so this is the
// generator its orderings draw from. Back to the seed it started with: an ordering made after
// this is the ordering a fresh process makes.
void reset_scotch_random_state() { SCOTCH_randomReset(); }

}  // namespace detail
}  // namespace mato::centroidal
