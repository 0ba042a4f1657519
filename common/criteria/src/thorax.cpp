#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/criteria/thorax.hpp>

namespace crashsweep::criteria {

HicResult thorax_acceleration_criterion(const Channel& thorax_frontal_acceleration_mps2,
                                        double max_window_s) {
  std::vector<double> magnitude(thorax_frontal_acceleration_mps2.values.size());
  for (std::size_t i = 0; i < magnitude.size(); ++i) {
    magnitude[i] = std::abs(thorax_frontal_acceleration_mps2.values[i]);
  }
  return hic(with_values(thorax_frontal_acceleration_mps2, std::move(magnitude)), max_window_s);
}

Peak viscous_criterion(const Channel& deflection_m, double torso_depth_m, double scale) {
  require_valid(deflection_m, 5, "viscous criterion deflection");
  if (!std::isfinite(torso_depth_m) || torso_depth_m <= 0.0) {
    throw std::invalid_argument(
        fmt::format("viscous criterion: torso depth must be positive, got {} m", torso_depth_m));
  }
  const std::vector<double>& d = deflection_m.values;
  const double interval_s = deflection_m.interval_s();
  Peak best{0.0, deflection_m.time_at(2)};
  for (std::size_t i = 2; i + 2 < d.size(); ++i) {
    // five-point central difference (R94 Annex 4)
    const double velocity =
        (8.0 * (d[i + 1] - d[i - 1]) - (d[i + 2] - d[i - 2])) / (12.0 * interval_s);
    const double value = scale * velocity * d[i] / torso_depth_m;
    if (value > best.value) best = Peak{value, deflection_m.time_at(i)};
  }
  return best;
}

double combined_thoracic_index(double spine_3ms_g, double deflection_max_m,
                               double acceleration_intercept_g, double deflection_intercept_m) {
  if (!(acceleration_intercept_g > 0.0) || !(deflection_intercept_m > 0.0)) {
    throw std::invalid_argument(fmt::format("CTI intercepts must be positive, got {} g and {} m",
                                            acceleration_intercept_g, deflection_intercept_m));
  }
  return spine_3ms_g / acceleration_intercept_g + deflection_max_m / deflection_intercept_m;
}

}  // namespace crashsweep::criteria
