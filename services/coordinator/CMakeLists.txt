# crashsweep-coordinator: jobs in, cases out to the pool, results into the store
add_executable(crashsweep-coordinator src/main.cpp src/coordinator.cpp)
target_link_libraries(crashsweep-coordinator PRIVATE crashsweep_service crashsweep_store crashsweep_study
  crashsweep_datafile crashsweep_idl CLI11::CLI11 spdlog::spdlog fmt::fmt)
crashsweep_apply_warnings(crashsweep-coordinator)
