#pragma once

#include <crashsweep/criteria/channel.hpp>
#include <crashsweep/criteria/resultant.hpp>

namespace crashsweep::criteria {

/// Probability of skull fracture (AIS >= 2) from HIC, thesis eq. 4-17 after Hertz:
///   p = N((ln HIC - μ) / σ),  μ = 6.96352, σ = 0.84664,  N the standard normal CDF.
/// (The thesis prints N(ln(HIC - μ)/σ); the form above is the one that gives its quoted 31 % at
/// HIC 700 and 48 % at HIC 1000.) Returns 0 for HIC <= 0. Throws std::invalid_argument for NaN.
double skull_fracture_probability(double hic);

/// GAMBIT (thesis eq. 4-19): max over time of [(a / 250 g)^2.5 + (α / 25 krad/s²)^2.5]^(1/2.5),
/// with a the resultant linear head acceleration in m/s² and α the resultant angular acceleration
/// in rad/s², on the same sampling. 1.0 is the 50 % line for irreversible head injury.
/// Returns the maximum and its time. Throws std::invalid_argument if the sampling differs.
Peak gambit(const Channel& linear_acceleration_mps2, const Channel& angular_acceleration_radps2);

/// What thesis Table 4-8 says of a head's rotation.
struct RotationalAssessment {
  /// Ommaya et al. (1967), 50 % cerebral concussion: α >= 1800 rad/s² for pulses under 20 ms,
  /// ω >= 30 rad/s for longer ones.
  bool concussion_50_percent = false;
  /// Löwenhielm (1975): bridging veins rupture at α >= 4500 rad/s² or ω >= 70 rad/s.
  bool bridging_vein_rupture = false;
  /// Advani et al. (1982): brain surface shearing for α above 2000 rad/s².
  bool brain_surface_shearing = false;
  /// Ommaya et al. (1967), general: the AIS level reached (0 when below AIS 2).
  int ommaya_ais = 0;
};

/// Assesses peak resultant angular acceleration (rad/s²), peak resultant angular velocity (rad/s)
/// and the duration of the acceleration pulse (s) against Table 4-8.
/// Throws std::invalid_argument for negative or non-finite inputs.
RotationalAssessment assess_rotation(double peak_angular_acceleration_radps2,
                                     double peak_angular_velocity_radps, double pulse_duration_s);

}  // namespace crashsweep::criteria
