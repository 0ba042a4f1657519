# reading TOML data files with errors that name file, line and key (header only)
add_library(crashsweep_datafile INTERFACE)
target_include_directories(crashsweep_datafile INTERFACE include)
target_link_libraries(crashsweep_datafile INTERFACE fmt::fmt tomlplusplus::tomlplusplus)
