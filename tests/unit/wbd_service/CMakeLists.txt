# Tests of mato-wbd's pieces in one process.
mato_add_test(test_wbd_worker_config LABEL planning SOURCES test_worker_config.cpp DEPS mato_wbd_service)
mato_add_test(test_wbd_planner_gate LABEL planning SOURCES test_planner_gate.cpp DEPS mato_wbd_service)
