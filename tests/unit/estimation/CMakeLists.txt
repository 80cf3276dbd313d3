# Tests of mato::estimation (ctest -L estimation): kinematics against the full model and finite
# differences, the Kalman filter on its own, the estimator on synthetic motions worked out from
# mato::model, and against the ODE simulator's ground truth.
mato_add_test(test_estimation LABEL estimation
  SOURCES
    test_leg_kinematics.cpp
    test_leg_odometry_filter.cpp
    test_state_estimator.cpp
  DEPS mato::estimation)

# Against the simulator's ground truth (mato::sim, ODE).
mato_add_test(test_estimation_sim LABEL estimation
  SOURCES test_estimator_sim.cpp
  DEPS mato::estimation mato::sim)
