#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/criteria/cfc_filter.hpp>

namespace crashsweep::criteria {
namespace {

// SAE J211-1 Appendix C: design frequency of the 2-pole Butterworth is 2.0775 times the class.
constexpr double kDesignFactor = 2.0775;
// J211 asks for a sample rate of at least 10 times the class (10 kHz for CFC 1000); 0.5 %
// slack lets a rate estimated from rounded time stamps through.
constexpr double kMinimumRateFactor = 10.0;
constexpr double kRateSlack = 0.995;
// start-up padding: at most this many periods of the class frequency at each end
constexpr double kPaddingPeriods = 10.0;

void require_rate(ChannelFrequencyClass cfc, double sample_rate_hz) {
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz < kRateSlack * minimum_sample_rate_hz(cfc)) {
    throw std::invalid_argument(
        fmt::format("sample rate {} Hz is too low for CFC {}: SAE J211 asks for at least {} Hz",
                    sample_rate_hz, class_number(cfc), minimum_sample_rate_hz(cfc)));
  }
}

// one recursive pass that starts in the steady state of its first sample
void filter_pass(const CfcCoefficients& c, std::vector<double>& samples) {
  double x1 = samples.front();
  double x2 = x1;
  double y1 = x1;
  double y2 = x1;
  for (double& sample : samples) {
    const double x0 = sample;
    const double y0 = c.a0 * x0 + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = x0;
    y2 = y1;
    y1 = y0;
    sample = y0;
  }
}

}  // namespace

ChannelFrequencyClass parse_channel_frequency_class(const std::string& text) {
  if (text == "60") return ChannelFrequencyClass::kCfc60;
  if (text == "180") return ChannelFrequencyClass::kCfc180;
  if (text == "600") return ChannelFrequencyClass::kCfc600;
  if (text == "1000") return ChannelFrequencyClass::kCfc1000;
  throw std::invalid_argument(
      fmt::format("unknown channel frequency class '{}' (expected 60, 180, 600 or 1000)", text));
}

int class_number(ChannelFrequencyClass cfc) { return static_cast<int>(cfc); }

double minimum_sample_rate_hz(ChannelFrequencyClass cfc) {
  return kMinimumRateFactor * class_number(cfc);
}

CfcCoefficients cfc_coefficients(ChannelFrequencyClass cfc, double sample_rate_hz) {
  require_rate(cfc, sample_rate_hz);
  const double interval_s = 1.0 / sample_rate_hz;
  const double omega_d = 2.0 * std::numbers::pi * kDesignFactor * class_number(cfc);
  const double omega_a = std::tan(omega_d * interval_s / 2.0);
  const double denominator = 1.0 + std::numbers::sqrt2 * omega_a + omega_a * omega_a;
  CfcCoefficients c;
  c.a0 = omega_a * omega_a / denominator;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (omega_a * omega_a - 1.0) / denominator;
  c.b2 = (-1.0 + std::numbers::sqrt2 * omega_a - omega_a * omega_a) / denominator;
  return c;
}

double cfc_amplitude_response(ChannelFrequencyClass cfc, double sample_rate_hz,
                              double frequency_hz) {
  const CfcCoefficients c = cfc_coefficients(cfc, sample_rate_hz);
  const double omega = 2.0 * std::numbers::pi * frequency_hz / sample_rate_hz;
  const std::complex<double> z1 = std::polar(1.0, -omega);
  const std::complex<double> z2 = z1 * z1;
  const std::complex<double> h = (c.a0 + c.a1 * z1 + c.a2 * z2) / (1.0 - c.b1 * z1 - c.b2 * z2);
  // forward and backward: the magnitude squared, no phase
  return std::norm(h);
}

Channel cfc_filter(const Channel& channel, ChannelFrequencyClass cfc) {
  require_valid(channel, 1, "CFC filter input");
  const CfcCoefficients c = cfc_coefficients(cfc, channel.sample_rate_hz);
  const std::vector<double>& x = channel.values;
  const std::size_t n = x.size();

  // odd reflection at both ends, as long as the record allows
  const auto wanted = static_cast<std::size_t>(
      std::ceil(kPaddingPeriods * channel.sample_rate_hz / class_number(cfc)));
  const std::size_t pad = std::min(wanted, n - 1);
  std::vector<double> padded;
  padded.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) padded.push_back(2.0 * x.front() - x[k]);
  padded.insert(padded.end(), x.begin(), x.end());
  for (std::size_t k = 1; k <= pad; ++k) padded.push_back(2.0 * x.back() - x[n - 1 - k]);

  // forward, then backward: zero phase
  filter_pass(c, padded);
  std::reverse(padded.begin(), padded.end());
  filter_pass(c, padded);
  std::reverse(padded.begin(), padded.end());

  const auto first = padded.begin() + static_cast<std::ptrdiff_t>(pad);
  return with_values(channel, std::vector<double>(first, first + static_cast<std::ptrdiff_t>(n)));
}

}  // namespace crashsweep::criteria
