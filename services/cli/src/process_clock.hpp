#pragma once

#include <ctime>

namespace crashsweep::cli {

/// CPU time this process has used so far, s (what a case's cpu_s reports).
inline double process_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace crashsweep::cli
