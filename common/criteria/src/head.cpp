#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/criteria/head.hpp>
#include <crashsweep/criteria/units.hpp>

namespace crashsweep::criteria {
namespace {

// thesis eq. 4-17 (Hertz): log-normal on HIC
constexpr double kFractureMu = 6.96352;
constexpr double kFractureSigma = 0.84664;

// thesis eq. 4-19
constexpr double kGambitLinear_g = 250.0;
constexpr double kGambitAngular_radps2 = 25000.0;
constexpr double kGambitExponent = 2.5;

// thesis Table 4-8, rad/s² and rad/s
constexpr double kConcussionAcceleration = 1800.0;
constexpr double kConcussionVelocity = 30.0;
constexpr double kConcussionPulse_s = 0.020;
constexpr double kVeinAcceleration = 4500.0;
constexpr double kVeinVelocity = 70.0;
constexpr double kShearingAcceleration = 2000.0;
constexpr double kOmmayaAis2 = 1700.0;
constexpr double kOmmayaAis3 = 3000.0;
constexpr double kOmmayaAis4 = 3900.0;
constexpr double kOmmayaAis5 = 4500.0;

}  // namespace

double skull_fracture_probability(double hic) {
  if (std::isnan(hic)) throw std::invalid_argument("skull fracture risk of a NaN HIC");
  if (hic <= 0.0) return 0.0;
  const double z = (std::log(hic) - kFractureMu) / kFractureSigma;
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

Peak gambit(const Channel& linear_acceleration_mps2, const Channel& angular_acceleration_radps2) {
  require_valid(linear_acceleration_mps2, 1, "GAMBIT linear acceleration");
  require_valid(angular_acceleration_radps2, 1, "GAMBIT angular acceleration");
  require_same_sampling(linear_acceleration_mps2, angular_acceleration_radps2, "GAMBIT");
  Peak best{0.0, linear_acceleration_mps2.start_time_s};
  for (std::size_t i = 0; i < linear_acceleration_mps2.values.size(); ++i) {
    const double linear = std::abs(to_g(linear_acceleration_mps2.values[i])) / kGambitLinear_g;
    const double angular = std::abs(angular_acceleration_radps2.values[i]) / kGambitAngular_radps2;
    const double value =
        std::pow(std::pow(linear, kGambitExponent) + std::pow(angular, kGambitExponent),
                 1.0 / kGambitExponent);
    if (value > best.value) best = Peak{value, linear_acceleration_mps2.time_at(i)};
  }
  return best;
}

RotationalAssessment assess_rotation(double peak_angular_acceleration_radps2,
                                     double peak_angular_velocity_radps, double pulse_duration_s) {
  const double alpha = peak_angular_acceleration_radps2;
  const double omega = peak_angular_velocity_radps;
  if (!(alpha >= 0.0) || !(omega >= 0.0) || !(pulse_duration_s >= 0.0) || !std::isfinite(alpha) ||
      !std::isfinite(omega) || !std::isfinite(pulse_duration_s)) {
    throw std::invalid_argument(fmt::format(
        "rotational assessment needs finite non-negative peaks, got α = {} rad/s², ω = {} rad/s, "
        "pulse {} s",
        alpha, omega, pulse_duration_s));
  }
  RotationalAssessment result;
  result.concussion_50_percent = pulse_duration_s < kConcussionPulse_s
                                     ? alpha >= kConcussionAcceleration
                                     : omega >= kConcussionVelocity;
  result.bridging_vein_rupture = alpha >= kVeinAcceleration || omega >= kVeinVelocity;
  result.brain_surface_shearing = alpha > kShearingAcceleration;
  if (omega <= kConcussionVelocity) {
    result.ommaya_ais = alpha > kOmmayaAis5 ? 5 : 0;
  } else if (alpha >= kOmmayaAis5) {
    result.ommaya_ais = 5;
  } else if (alpha >= kOmmayaAis4) {
    result.ommaya_ais = 4;
  } else if (alpha >= kOmmayaAis3) {
    result.ommaya_ais = 3;
  } else if (alpha >= kOmmayaAis2) {
    result.ommaya_ais = 2;
  }
  return result;
}

}  // namespace crashsweep::criteria
