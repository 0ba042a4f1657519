#pragma once

// Test signals with known criteria, built from their formulas, not from the code under test.
#include <cmath>
#include <numbers>
#include <vector>

#include <crashsweep/criteria/channel.hpp>
#include <crashsweep/criteria/units.hpp>

namespace crashsweep::testing {

/// A half-sine A sin(π (t - t0) / T) in g, given as m/s², zero outside [t0, t0 + T], sampled at
/// `rate_hz` from 0 to `record_s`.
inline criteria::Channel half_sine_mps2(double amplitude_g, double duration_s, double rate_hz,
                                        double start_s = 0.010, double record_s = 0.100) {
  criteria::Channel channel{0.0, rate_hz, {}};
  const auto samples = static_cast<std::size_t>(std::llround(record_s * rate_hz)) + 1;
  channel.values.resize(samples, 0.0);
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) / rate_hz - start_s;
    if (t >= 0.0 && t <= duration_s) {
      channel.values[i] =
          criteria::from_g(amplitude_g * std::sin(std::numbers::pi * t / duration_s));
    }
  }
  return channel;
}

/// A rectangle of `amplitude_g` on [start_s, start_s + duration_s], in m/s².
inline criteria::Channel rectangle_mps2(double amplitude_g, double duration_s, double rate_hz,
                                        double start_s = 0.010, double record_s = 0.100) {
  criteria::Channel channel{0.0, rate_hz, {}};
  const auto samples = static_cast<std::size_t>(std::llround(record_s * rate_hz)) + 1;
  const auto first = static_cast<std::size_t>(std::llround(start_s * rate_hz));
  const auto last = static_cast<std::size_t>(std::llround((start_s + duration_s) * rate_hz));
  channel.values.resize(samples, 0.0);
  for (std::size_t i = first; i <= last && i < samples; ++i)
    channel.values[i] = criteria::from_g(amplitude_g);
  return channel;
}

/// A sinusoid of amplitude 1 at `frequency_hz`.
inline criteria::Channel sine(double frequency_hz, double rate_hz, double record_s) {
  criteria::Channel channel{0.0, rate_hz, {}};
  const auto samples = static_cast<std::size_t>(std::llround(record_s * rate_hz)) + 1;
  channel.values.resize(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    channel.values[i] =
        std::sin(2.0 * std::numbers::pi * frequency_hz * static_cast<double>(i) / rate_hz);
  }
  return channel;
}

}  // namespace crashsweep::testing
