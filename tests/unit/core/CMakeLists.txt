mato_add_test(test_core LABEL core SOURCES test_yaml.cpp test_clock.cpp test_systemd_notify.cpp DEPS mato::core)
