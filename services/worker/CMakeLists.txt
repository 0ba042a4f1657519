# crashsweep-worker: one worker of the pool. Its case runner is a library so the benchmarks can
# run the same cases in-process
add_library(crashsweep_case_runner STATIC src/case_runner.cpp)
target_include_directories(crashsweep_case_runner PUBLIC src)
target_link_libraries(crashsweep_case_runner PUBLIC crashsweep_study PRIVATE crashsweep_cli_commands crashsweep_datafile fmt::fmt nlohmann_json::nlohmann_json)
crashsweep_apply_warnings(crashsweep_case_runner)

add_executable(crashsweep-worker src/main.cpp src/worker.cpp)
target_link_libraries(crashsweep-worker PRIVATE crashsweep_case_runner crashsweep_service crashsweep_idl CLI11::CLI11 spdlog::spdlog fmt::fmt)
crashsweep_apply_warnings(crashsweep-worker)
