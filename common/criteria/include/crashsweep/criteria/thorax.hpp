#pragma once

#include <crashsweep/criteria/channel.hpp>
#include <crashsweep/criteria/hic.hpp>
#include <crashsweep/criteria/resultant.hpp>

namespace crashsweep::criteria {

/// ThAC as thesis section 6.2 used it to calibrate the pedestrian model against the crash test
/// (Tables 6-3 and 6-5): the HIC integral applied to the thorax acceleration on its frontal
/// (x) axis alone, in m/s², taken as a magnitude per sample, with a window limit (36 ms by
/// default, the longer of the two HIC limits; the thesis does not state its window).
/// Same units and throws as hic().
HicResult thorax_acceleration_criterion(const Channel& thorax_frontal_acceleration_mps2,
                                        double max_window_s = 0.036);

/// Viscous criterion (thesis eq. 4-22): VC(t) = scale · dD/dt · D(t) / b, with D the chest
/// deflection in m, b the initial torso depth in m, dD/dt by the five-point central difference
/// of ECE R94 / SAE J1727. The thesis form has scale 1; R94 uses 1.3 with b = 0.229 m for the
/// Hybrid III. Returns the largest VC in m/s and its time.
/// Throws std::invalid_argument for b <= 0 or fewer than five samples.
Peak viscous_criterion(const Channel& deflection_m, double torso_depth_m, double scale = 1.0);

/// Combined Thoracic Index (thesis eq. 4-23): A_max / A_int + D_max / D_int, with A_max the 3 ms
/// clip of the spine resultant acceleration in g and D_max the peak chest deflection in m. The
/// intercepts default to Table 4-20's 60 g and 76 mm. Throws std::invalid_argument for
/// non-positive intercepts.
double combined_thoracic_index(double spine_3ms_g, double deflection_max_m,
                               double acceleration_intercept_g = 60.0,
                               double deflection_intercept_m = 0.076);

}  // namespace crashsweep::criteria
