# channel files: CSV with a time column and named data columns
add_library(crashsweep_channels STATIC src/channel_csv.cpp)
target_include_directories(crashsweep_channels PUBLIC include)
target_link_libraries(crashsweep_channels PUBLIC crashsweep_criteria PRIVATE fmt::fmt)
crashsweep_apply_warnings(crashsweep_channels)
