# the crashsweep command; its commands are a library so tests can call them in-process
add_library(crashsweep_cli_commands STATIC src/criteria_command.cpp src/criteria_json.cpp src/crash_json.cpp src/simulate_command.cpp
  src/ride_command.cpp src/svg_plot.cpp)
target_include_directories(crashsweep_cli_commands PUBLIC src)
target_link_libraries(crashsweep_cli_commands
  PUBLIC crashsweep_channels crashsweep_criteria crashsweep_sim crashsweep_planar nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
crashsweep_apply_warnings(crashsweep_cli_commands)

add_executable(crashsweep src/main.cpp)
target_link_libraries(crashsweep PRIVATE crashsweep_cli_commands CLI11::CLI11)
crashsweep_apply_warnings(crashsweep)
