# the mato command line: one Command per subcommand (see command.hpp)
mato_add_executable(mato
  SOURCES main.cpp model_command.cpp model_eval.cpp
  DEPS mato::model CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(mato PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
