# mato::report: what the reports and the demo compute from stored plans and sim logs (flight
# metrics, tracking series, Table I against the paper) and the figures they draw (gnuplot
# scripts). Running gnuplot and writing HTML is the `mato report` command's job.
mato_add_library(report
  SOURCES src/flight_log.cpp src/flight_metrics.cpp src/figure.cpp src/paper_values.cpp src/plan_record.cpp src/table_one.cpp src/figures.cpp src/inertia_shape.cpp src/campaign_figures.cpp src/convergence.cpp
  DEPS mato::core mato::model mato::motion mato::centroidal mato::consensus
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
