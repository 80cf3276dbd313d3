# Tests of mato::report (ctest -L report).
mato_add_test(test_report LABEL report
  SOURCES test_flight_log.cpp test_flight_metrics.cpp test_figure.cpp test_plan_record.cpp test_tables_figures.cpp test_inertia_shape.cpp test_campaign_figures.cpp
  DEPS mato::report mato::sim)
