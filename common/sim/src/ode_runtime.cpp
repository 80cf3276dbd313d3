#include "mato/sim/ode_runtime.hpp"

#include <ode/ode.h>

#include "mato/core/error.hpp"

namespace mato::sim {

namespace {

struct OdeLibrary {
  OdeLibrary() {
    ensure(dInitODE2(0) != 0, "ODE: dInitODE2 failed");
    ensure(dCheckConfiguration("ODE_double_precision") != 0,
           "ODE was built in single precision ({}); mato::sim needs libode built with dDOUBLE",
           dGetConfiguration());
  }
};

}  // namespace

void ensure_ode_initialized() {
  static const OdeLibrary library;  // dInitODE2 once per process
  thread_local const bool thread_ready = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  ensure(thread_ready, "ODE: dAllocateODEDataForThread failed on this thread");
}

const char* ode_configuration() {
  ensure_ode_initialized();
  return dGetConfiguration();
}

}  // namespace mato::sim
