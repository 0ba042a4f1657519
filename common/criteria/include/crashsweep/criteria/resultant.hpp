#pragma once

#include <crashsweep/criteria/channel.hpp>

namespace crashsweep::criteria {

/// Resultant sqrt(x² + y² + z²) per sample of three axes with the same sampling.
/// Throws std::invalid_argument if the sampling differs.
Channel resultant(const Channel& x, const Channel& y, const Channel& z);

/// Largest value of a channel and when it occurred.
struct Peak {
  double value = 0.0;
  double time_s = 0.0;
};

/// The largest value (first occurrence on ties). Throws std::invalid_argument on an empty channel.
Peak peak(const Channel& channel);

/// The value of largest magnitude, with its sign. Throws std::invalid_argument on an empty channel.
Peak peak_magnitude(const Channel& channel);

}  // namespace crashsweep::criteria
