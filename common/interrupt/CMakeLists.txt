# a case stopped from outside its physics: a time limit, a cancel, a superseded attempt; the step
# loops of sim and planar check it, the runner installs it, the worker triggers it
add_library(crashsweep_interrupt STATIC src/case_interrupt.cpp)
target_include_directories(crashsweep_interrupt PUBLIC include)
target_link_libraries(crashsweep_interrupt PRIVATE fmt::fmt)
crashsweep_apply_warnings(crashsweep_interrupt)
