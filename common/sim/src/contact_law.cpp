#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/sim/contact_law.hpp>

namespace crashsweep::sim {

double damping_ramp(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return u * u * (3.0 - 2.0 * u);
}

void require_valid(const ContactLaw& law, const char* what) {
  const bool finite = std::isfinite(law.stiffness) && std::isfinite(law.exponent) &&
                      std::isfinite(law.damping_nspm) && std::isfinite(law.damping_depth_m) &&
                      std::isfinite(law.friction_coefficient) &&
                      std::isfinite(law.friction_velocity_mps);
  if (!finite || law.stiffness < 0.0 || law.exponent <= 0.0 || law.damping_nspm < 0.0 ||
      law.damping_depth_m <= 0.0 || law.friction_coefficient < 0.0 ||
      law.friction_velocity_mps <= 0.0) {
    throw std::invalid_argument(
        fmt::format("{}: contact law needs K >= 0, e > 0, B >= 0, d > 0, mu >= 0, v_friction > 0 "
                    "(got K {}, e {}, "
                    "B {}, d {}, mu {}, v_friction {})",
                    what, law.stiffness, law.exponent, law.damping_nspm, law.damping_depth_m,
                    law.friction_coefficient, law.friction_velocity_mps));
  }
}

double normal_force_n(const ContactLaw& law, double penetration_m, double penetration_rate_mps) {
  if (penetration_m <= 0.0) return 0.0;
  const double elastic = law.stiffness * std::pow(penetration_m, law.exponent);
  const double viscous =
      law.damping_nspm * damping_ramp(penetration_m / law.damping_depth_m) * penetration_rate_mps;
  // a contact pushes, never pulls
  return std::max(0.0, elastic + viscous);
}

double friction_force_n(const ContactLaw& law, double normal_force, double slip_speed_mps) {
  return law.friction_coefficient * normal_force *
         std::min(1.0, std::abs(slip_speed_mps) / law.friction_velocity_mps);
}

}  // namespace crashsweep::sim
