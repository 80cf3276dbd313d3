# Tests of mato::hardware (ctest -L hardware): frames against hand-built byte vectors,
# conversions against the robots.md table worked by hand, the emulated board's law, the
# transports, the VN-100 parser, the safety layer, and the real-time loop accounting.
mato_add_test(test_hardware LABEL hardware
  SOURCES
    test_spine_frame.cpp
    test_spine_conversion.cpp
    test_spine_board_emulator.cpp
    test_vn100.cpp
    test_safety.cpp
    test_spine_link.cpp
    test_realtime.cpp
  DEPS mato::hardware Threads::Threads)

# The emulated robot (simulator behind the spine and IMU protocols).
mato_add_test(test_hardware_emulator LABEL hardware
  SOURCES test_emulated_robot.cpp
  DEPS mato::hardware_emulator Threads::Threads)
