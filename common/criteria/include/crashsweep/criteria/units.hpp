#pragma once

namespace crashsweep::criteria {

/// Standard gravity in m/s² (ISO 80000-3, CIPM 1901). The one factor between SI and "g".
inline constexpr double kStandardGravity_mps2 = 9.80665;

/// Converts an acceleration from m/s² to multiples of standard gravity.
constexpr double to_g(double acceleration_mps2) {
  return acceleration_mps2 / kStandardGravity_mps2;
}

/// Converts an acceleration from multiples of standard gravity to m/s².
constexpr double from_g(double acceleration_g) { return acceleration_g * kStandardGravity_mps2; }

}  // namespace crashsweep::criteria
