# Tests of mato::ocp (ctest -L ocp), on small robot-free problems with known answers.
# FDDP and the executor: LQ against the closed-form Riccati / KKT solution, first-order
# optimality by finite differences, gap closing, cancelling, bad input.
mato_add_test(test_ocp_fddp LABEL ocp
  SOURCES test_fddp.cpp
  DEPS mato::ocp)
