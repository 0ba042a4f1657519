# where an installed crashsweep keeps its files: programs in bin/, data in share/crashsweep/,
# found from the running program's own location (the build tree has the same layout)
add_library(crashsweep_layout STATIC src/install_layout.cpp)
target_include_directories(crashsweep_layout PUBLIC include)
# the one path compiled in is relative (bin/ to share/crashsweep/), so every clone and every
# install prefix compiles the same unit
file(RELATIVE_PATH crashsweep_share_from_bin /prefix/${CMAKE_INSTALL_BINDIR}
  /prefix/${CRASHSWEEP_SHARE_DIR})
set_source_files_properties(src/install_layout.cpp PROPERTIES
  COMPILE_DEFINITIONS CRASHSWEEP_SHARE_FROM_BIN="${crashsweep_share_from_bin}")
target_link_libraries(crashsweep_layout PRIVATE fmt::fmt)
crashsweep_apply_warnings(crashsweep_layout)
