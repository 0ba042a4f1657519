#pragma once

#include <vector>

namespace crashsweep::sim {

/// Where a crash run's time went, for a profile by phase (tests/bench/crash_profile.cpp): the
/// thread's CPU time of the set-up (the scene built and the rider settled) and of what follows
/// the last step (the channels filtered, the criteria), and the time each step of the run took
/// (forces, contacts, the ODE step, the sensors) by the steady clock: on an otherwise idle core
/// that is its CPU time, and it is read in 30 ns where the thread's CPU clock takes 1.3 us (a
/// system call on the CI machine's kvm-clock), which would add a tenth to every step. Taking the
/// times only reads clocks: the run is the same bit for bit with or without them. (The CPU times
/// are sim::thread_cpu_s(), thread_cpu.hpp.)
struct StepTimes {
  double setup_cpu_s = 0.0;
  std::vector<double> step_end_s;   ///< simulated time at the end of each step, s
  std::vector<double> step_wall_s;  ///< the time each step took (steady clock), s
  std::vector<bool> step_fine;      ///< whether it was a fine step
  double report_cpu_s = 0.0;
};

}  // namespace crashsweep::sim
