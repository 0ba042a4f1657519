# the planar ride model of thesis chapter 5 / appendix A1 on SUNDIALS CVODE and Eigen
add_library(crashsweep_planar STATIC
  src/ride_model.cpp
  src/manoeuvre.cpp
  src/planar_system.cpp
  src/ride_simulation.cpp)
target_include_directories(crashsweep_planar PUBLIC include)
target_link_libraries(crashsweep_planar
  PUBLIC Eigen3::Eigen crashsweep_datafile
  PRIVATE crashsweep_interrupt crashsweep_layout SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense fmt::fmt)
crashsweep_apply_warnings(crashsweep_planar)
