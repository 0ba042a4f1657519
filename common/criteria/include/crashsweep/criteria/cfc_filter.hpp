#pragma once

#include <string>
#include <vector>

#include <crashsweep/criteria/channel.hpp>

namespace crashsweep::criteria {

/// The channel frequency classes of SAE J211-1 (and ISO 6487). The value is the class number,
/// which is also the corridor's upper frequency F_H in Hz.
enum class ChannelFrequencyClass { kCfc60 = 60, kCfc180 = 180, kCfc600 = 600, kCfc1000 = 1000 };

/// Parses "60", "180", "600" or "1000". Throws std::invalid_argument for anything else.
ChannelFrequencyClass parse_channel_frequency_class(const std::string& text);

/// The class number (60, 180, 600, 1000).
int class_number(ChannelFrequencyClass cfc);

/// Lowest sample rate in Hz this project accepts for a class: 10 times the class number, as SAE
/// J211 asks (10 kHz for CFC 1000).
double minimum_sample_rate_hz(ChannelFrequencyClass cfc);

/// Coefficients of one pass of the J211-1 Appendix C 2-pole Butterworth low-pass:
///   y[n] = a0 x[n] + a1 x[n-1] + a2 x[n-2] + b1 y[n-1] + b2 y[n-2]
/// with design frequency 2.0775 CFC, prewarped for the bilinear transform.
struct CfcCoefficients {
  double a0 = 0.0;
  double a1 = 0.0;
  double a2 = 0.0;
  double b1 = 0.0;
  double b2 = 0.0;
};

/// Coefficients for `cfc` at `sample_rate_hz`. Throws std::invalid_argument if the rate is below
/// minimum_sample_rate_hz(cfc).
CfcCoefficients cfc_coefficients(ChannelFrequencyClass cfc, double sample_rate_hz);

/// Analytic amplitude ratio of the whole filter (forward and backward pass, so |H|^2 of one pass)
/// at `frequency_hz`. Throws std::invalid_argument like cfc_coefficients.
double cfc_amplitude_response(ChannelFrequencyClass cfc, double sample_rate_hz,
                              double frequency_hz);

/// Filters a channel per SAE J211-1 Appendix C: one pass forward, one pass backward, so the
/// result has no phase shift. The unit of the values is kept.
///
/// Start-up: J211 leaves the treatment of the ends to the user. Here each end is extended by an
/// odd reflection about the end sample (x[-k] = 2 x[0] - x[k]), as long as the record allows and
/// at most ten periods of the class frequency, and each pass starts from the steady state of its
/// first padded sample. A constant signal therefore comes out unchanged, and a signal that starts
/// or ends with a slope is not bent toward zero at the ends. The padding is dropped afterwards.
///
/// Throws std::invalid_argument if the rate is too low for the class, the channel is empty or a
/// value is not finite.
Channel cfc_filter(const Channel& channel, ChannelFrequencyClass cfc);

}  // namespace crashsweep::criteria
