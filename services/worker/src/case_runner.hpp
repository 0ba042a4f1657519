#pragma once

#include <string>
#include <utility>
#include <vector>

#include <crashsweep/study/parameters.hpp>

namespace crashsweep::worker {

/// How one case ended, as a worker reports it.
struct CaseRun {
  std::string status = "ok";  ///< "ok", "diverged", "failed" (the run broke) or "invalid"
  std::string message;
  /// hic15_main, hic36_main, peak_g_main, hic15_floor, hic36_floor, peak_g_floor, thac,
  /// throw_distance_m: those the scenario produced (a drop's one impact is its main impact)
  std::vector<std::pair<std::string, double>> metrics;
  std::string result_json = "{}";  ///< what `crashsweep simulate|ride --format json` prints
  double cpu_s = 0.0;              ///< CPU time of the calling thread, s
  double simulated_s = 0.0;        ///< the physical time the case covered, s
};

/// Runs one case of `scenario` on the calling thread: the same runner as `crashsweep simulate`
/// (crashes and drops) and `crashsweep ride`, on a fresh ODE world or CVODE integrator of its
/// own. Never throws: a case that cannot run comes back with status "invalid" (its parameters or
/// a model file are wrong) or "failed" (anything else), and the reason in the message.
CaseRun run_case(const std::string& scenario, const study::CaseParameters& parameters);

}  // namespace crashsweep::worker
