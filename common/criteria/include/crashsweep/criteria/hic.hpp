#pragma once

#include <crashsweep/criteria/channel.hpp>

namespace crashsweep::criteria {

/// The window that maximises HIC and its value.
struct HicResult {
  double value = 0.0;  ///< dimensionless (acceleration in g, time in s, as HIC is defined)
  double t1_s = 0.0;   ///< window start
  double t2_s = 0.0;   ///< window end
};

/// Head Injury Criterion (thesis eq. 4-16):
///   HIC = max over t1 < t2 <= t1 + max_window_s of (t2 - t1) [ 1/(t2 - t1) ∫ a dt ]^2.5
/// over every pair of samples, with the integral by the trapezoidal rule and `a` the resultant
/// head acceleration in m/s² (converted to g inside). Windows whose integral is not positive
/// count as zero; a channel without positive acceleration has HIC 0 at t1 = t2 = start.
///
/// The search is exact to 1e-12 relative: a start is skipped only when an upper bound of every
/// window from it (S_max a_max^1.5, the largest reachable integral times the largest acceleration
/// to the 1.5) cannot beat the best found, so the quiet parts of a long record cost one
/// comparison per sample.
///
/// Throws std::invalid_argument if max_window_s is not positive or the channel has fewer than two
/// samples or a non-finite value.
HicResult hic(const Channel& acceleration_mps2, double max_window_s);

/// HIC with the 15 ms window limit.
inline HicResult hic15(const Channel& acceleration_mps2) { return hic(acceleration_mps2, 0.015); }

/// HIC with the 36 ms window limit.
inline HicResult hic36(const Channel& acceleration_mps2) { return hic(acceleration_mps2, 0.036); }

}  // namespace crashsweep::criteria
