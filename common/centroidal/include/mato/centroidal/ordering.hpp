#pragma once
// MUMPS's SCOTCH ordering of the KKT systems, made reproducible.
//
// SCOTCH's nested dissection is the cheapest fill-reducing ordering of the CEN's KKT systems
// here (docs/centroidal.md, "Ipopt options"), but by itself not reproducible: it draws from a
// process-wide random generator whose state carries over from one solve to the next, and it
// splits its work over as many threads as the process has cores, so its result depends on their
// scheduling. solve() resets the generator before each solve that orders with SCOTCH. The thread
// count SCOTCH reads from the environment (SCOTCH_PTHREAD_NUMBER) at every ordering, so a
// program sets it once, before it starts any thread.
namespace mato::centroidal {

// Sets SCOTCH_PTHREAD_NUMBER=1 for this process. Call at the top of main(), before any thread
// starts (setenv is not thread-safe): mato-cen, the mato command line and the planning
// benchmarks do; ctest sets it for every test.
void run_scotch_on_one_thread();

// Whether SCOTCH orders on one thread in this process (SCOTCH_PTHREAD_NUMBER is 1). Only then is
// a solve with SolverSettings::Ordering::Scotch reproducible; otherwise solve() orders with AMF
// and names it in SolverStats::ordering.
bool scotch_runs_on_one_thread();

}  // namespace mato::centroidal
