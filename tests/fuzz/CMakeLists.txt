# libFuzzer targets (CRASHSWEEP_FUZZ=ON, clang): one per parser of outside bytes, each run as a
# test for a fixed number of executions from its seed corpus in tests/fuzz/<name>/ (new inputs
# go to a corpus under the build tree; the seeds are never written)
set(CRASHSWEEP_FUZZ_RUNS 20000 CACHE STRING "executions of each fuzz target in its test")
function(crashsweep_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${name}
    COMMAND bash -c "mkdir -p \"$1\" && \"$0\" -seed=1 -runs=$2 -timeout=20 -rss_limit_mb=2048 -max_len=65536 \"$1\" \"$3\""
      $<TARGET_FILE:fuzz_${name}> ${CMAKE_CURRENT_BINARY_DIR}/corpus-${name}
      ${CRASHSWEEP_FUZZ_RUNS} ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endfunction()

crashsweep_fuzz_target(job_file crashsweep_study crashsweep_datafile)
crashsweep_fuzz_target(channel_csv crashsweep_channels)
crashsweep_fuzz_target(model_data crashsweep_sim crashsweep_datafile)
crashsweep_fuzz_target(messages crashsweep_service crashsweep_idl)
