# benchmarks: they print figures; no test asserts on time
find_package(benchmark REQUIRED)

add_executable(crashsweep_criteria_bench criteria_bench.cpp)
target_link_libraries(crashsweep_criteria_bench PRIVATE crashsweep_criteria benchmark::benchmark)

# run once, briefly, in the suite so a broken benchmark is noticed; figures come from deploy/bench.sh
add_test(NAME bench.criteria_smoke COMMAND crashsweep_criteria_bench --benchmark_min_time=0.01)
set_tests_properties(bench.criteria_smoke PROPERTIES LABELS bench)

add_executable(crashsweep_body_bench body_bench.cpp)
target_link_libraries(crashsweep_body_bench PRIVATE crashsweep_sim benchmark::benchmark)
add_test(NAME bench.body_smoke COMMAND crashsweep_body_bench --benchmark_min_time=0.01)
set_tests_properties(bench.body_smoke PROPERTIES LABELS bench)

add_executable(crashsweep_crash_bench crash_bench.cpp)
target_link_libraries(crashsweep_crash_bench PRIVATE crashsweep_sim benchmark::benchmark)
add_test(NAME bench.crash_smoke COMMAND crashsweep_crash_bench --benchmark_filter=ptw50)
set_tests_properties(bench.crash_smoke PROPERTIES LABELS bench)

add_executable(crashsweep_ride_bench ride_bench.cpp)
target_link_libraries(crashsweep_ride_bench PRIVATE crashsweep_planar benchmark::benchmark)
add_test(NAME bench.ride_smoke COMMAND crashsweep_ride_bench --benchmark_min_time=0.01 --benchmark_filter=adams)
set_tests_properties(bench.ride_smoke PROPERTIES LABELS bench)

# the service: processes on loopback (the suite runs it on a few cases; deploy/bench.sh in full)
add_executable(crashsweep_service_bench service_bench.cpp)
target_include_directories(crashsweep_service_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(crashsweep_service_bench PRIVATE crashsweep_test_paths crashsweep_runner crashsweep_store crashsweep_study crashsweep_process fmt::fmt)
add_dependencies(crashsweep_service_bench crashsweep crashsweep-coordinator crashsweep-worker)
add_test(NAME bench.service_smoke COMMAND crashsweep_service_bench --quick)
set_tests_properties(bench.service_smoke PROPERTIES LABELS bench
  ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/cyclonedds/loopback.xml;CRASHSWEEP_BENCH_DOMAIN=70")

# where a crash case's CPU time goes, by phase, over the nine Table 7-1 cases (deploy/bench.sh)
add_executable(crashsweep_crash_profile crash_profile.cpp)
target_link_libraries(crashsweep_crash_profile PRIVATE crashsweep_sim fmt::fmt)
add_test(NAME bench.crash_profile_smoke COMMAND crashsweep_crash_profile --quick)
set_tests_properties(bench.crash_profile_smoke PROPERTIES LABELS bench)

# the side-by-side benchmark against a previous build: here the build against itself, one case
# (the script runs; its ratios are figures, never asserted on)
add_test(NAME bench.crash_against_smoke
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/crash_against.py --quick
                 --previous $<TARGET_FILE:crashsweep> --binary $<TARGET_FILE:crashsweep>)
set_tests_properties(bench.crash_against_smoke PROPERTIES LABELS bench)
