# mato::qp: dense convex QP solver (Goldfarb-Idnani dual active set) for the MPC. docs/qp.md.
mato_add_library(qp
  SOURCES
    src/problem.cpp
    src/result.cpp
    src/workspace.cpp
    src/validate.cpp
    src/cholesky.cpp
    src/reduction.cpp
    src/active_factorization.cpp
    src/dual_active_set.cpp
    src/solve.cpp
    src/active_set_at.cpp
  DEPS mato::core)
