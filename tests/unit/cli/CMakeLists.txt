# tests of the mato command line: they run the real binary
mato_add_test(test_cli_model LABEL cli
  SOURCES test_cli_model.cpp cli_runner.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp mato_urdfdom)
target_compile_definitions(test_cli_model PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>")
add_dependencies(test_cli_model mato)
