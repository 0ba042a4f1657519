#pragma once

#include <ctime>

namespace crashsweep::sim {

/// CPU time the calling thread has used so far, s (CLOCK_THREAD_CPUTIME_ID): what a case's cpu_s
/// reports (a case runs on one thread, a worker one case per slot thread), and the set-up and
/// report times of StepTimes.
inline double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace crashsweep::sim
