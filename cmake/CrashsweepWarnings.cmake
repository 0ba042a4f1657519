# crashsweep_apply_warnings(TARGET): the project's warning set, -Werror when CRASHSWEEP_WERROR
# is on, and the sanitizers when CRASHSWEEP_SANITIZE is on. The warnings apply to our C++ only:
# a target may also compile the C that Cyclone's idlc generates from idl/crashsweep.idl.
set(CRASHSWEEP_CXX_WARNINGS
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)

function(crashsweep_apply_warnings target)
  target_compile_options(${target} PRIVATE "$<$<COMPILE_LANGUAGE:CXX>:${CRASHSWEEP_CXX_WARNINGS}>")
  if(CRASHSWEEP_WERROR)
    target_compile_options(${target} PRIVATE "$<$<COMPILE_LANGUAGE:CXX>:-Werror>")
  endif()
endfunction()

# the fuzz targets' libraries carry libFuzzer's coverage instrumentation (clang only)
if(CRASHSWEEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CRASHSWEEP_FUZZ needs clang (CXX=clang++ CC=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CRASHSWEEP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
