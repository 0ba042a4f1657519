#pragma once

#include <crashsweep/criteria/channel.hpp>
#include <crashsweep/criteria/resultant.hpp>

namespace crashsweep::criteria {

/// Femur force criterion (thesis 4.5.7): the compressive force may not exceed a limit that
/// depends on how long it lasts, 9.07 kN at 0 ms falling linearly to 7.58 kN at 10 ms and
/// 7.58 kN beyond. Duration is cumulative: the time the force spends at or above a level.
struct FemurForceResult {
  double peak_compression_n = 0.0;
  /// max over levels F of F / limit(duration above F); above 1 the criterion is failed
  double limit_ratio = 0.0;
  /// cumulative duration at the level that set limit_ratio
  double critical_duration_s = 0.0;
};

/// Femur force criterion of an axial force channel in N, positive in compression.
/// Throws std::invalid_argument for an empty channel or a non-finite value.
FemurForceResult femur_force_criterion(const Channel& axial_compression_n);

/// The 4.5.7 limit in N for a compression lasting `duration_s`.
double femur_force_limit_n(double duration_s);

/// Tibia index (thesis eq. 4-24): max over time of |M| / 225 N m + F / 35.9 kN, with M the
/// resultant bending moment in N m and F the axial force in N, positive in compression (tension
/// counts as zero). Throws std::invalid_argument if the sampling differs.
Peak tibia_index(const Channel& bending_moment_nm, const Channel& axial_compression_n);

}  // namespace crashsweep::criteria
