#pragma once
// ODE's process-wide initialisation, the one piece of global state mato::sim cannot avoid.
//
// ODE keeps library-wide tables (collider dispatch, thread-local collision scratch) that
// dInitODE2 sets up once per process. ensure_ode_initialized() does that behind a
// function-local static (thread-safe since C++11) and, on every calling thread once, also
// allocates ODE's per-thread collision data (dAllocateODEDataForThread). Every World calls it
// on construction and before each step, so callers never have to. ODE is never closed
// (dCloseODE): its tables live until the process exits, as the library intends.
namespace mato::sim {

// Idempotent and thread-safe. Throws mato::Error if the linked ODE is not double precision
// (mato's state and the model library are double; a single-precision ODE would silently
// round every body pose to 7 digits).
void ensure_ode_initialized();

// "0.16.2 double precision, ..." from dGetConfiguration, for logs.
const char* ode_configuration();

}  // namespace mato::sim
