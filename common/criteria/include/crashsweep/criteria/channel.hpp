#pragma once

#include <cstddef>
#include <vector>

namespace crashsweep::criteria {

/// A uniformly sampled signal: sample i was taken at start_time_s + i / sample_rate_hz.
/// The unit of the values is the caller's; each criterion says which unit it expects.
struct Channel {
  double start_time_s = 0.0;
  double sample_rate_hz = 0.0;
  std::vector<double> values;

  /// Sampling interval in seconds.
  [[nodiscard]] double interval_s() const { return 1.0 / sample_rate_hz; }

  /// Time of sample `index` in seconds.
  [[nodiscard]] double time_at(std::size_t index) const {
    return start_time_s + static_cast<double>(index) / sample_rate_hz;
  }

  /// Duration from the first to the last sample in seconds (0 for fewer than two samples).
  [[nodiscard]] double duration_s() const {
    return values.size() < 2 ? 0.0 : static_cast<double>(values.size() - 1) / sample_rate_hz;
  }
};

/// Throws std::invalid_argument unless the channel has a positive finite sample rate and at
/// least `minimum_samples` samples, all finite. `what` names the channel in the message.
void require_valid(const Channel& channel, std::size_t minimum_samples, const char* what);

/// Throws std::invalid_argument unless `a` and `b` have the same start, rate and length.
void require_same_sampling(const Channel& a, const Channel& b, const char* what);

/// The same sampling as `like`, with new values.
Channel with_values(const Channel& like, std::vector<double> values);

}  // namespace crashsweep::criteria
