#pragma once

// The criteria of a finished crash run. Private to crashsweep_sim.

#include <crashsweep/sim/crash_case.hpp>

namespace crashsweep::sim {

/// Fills the phases and criteria of `result` from its sensors and contact log: the main impact
/// (first rider-vehicle contact + 150 ms), the floor impact (first head or helmet contact with
/// the road after it, to the end), ThAC, chest 3 ms, upper neck peaks against Table 4-14, femur
/// forces, head angular acceleration and GAMBIT, the first segment on the road.
void report_crash(CrashResult& result);

}  // namespace crashsweep::sim
