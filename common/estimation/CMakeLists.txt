# mato::estimation: the hardware state estimator (docs/gateway.md): orientation from the IMU,
# base position and velocity from leg kinematics + IMU in a linear Kalman filter, contacts
# from joint torques. Pure computation on mato::model.
mato_add_library(estimation
  SOURCES
    src/leg_kinematics.cpp
    src/contact_estimator.cpp
    src/leg_odometry_filter.cpp
    src/state_estimator.cpp
  DEPS mato::core mato::model)
