# Tests of mato-wbd's pieces in one process.
mato_add_test(test_wbd_worker_config LABEL planning SOURCES test_worker_config.cpp DEPS mato_wbd_service)
