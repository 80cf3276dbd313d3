# Tests of mato::check (ctest -L check): each check alone against a hand-made trajectory whose
# answer is known without the checker (static balance, free fall, a foot moved by a known
# distance by inverse kinematics here, forces and limits set by hand).
mato_add_test(test_check LABEL check
  SOURCES test_check_support.cpp test_check_dynamics.cpp test_check_contacts.cpp
          test_check_limits.cpp
  DEPS mato::check)
