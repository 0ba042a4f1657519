#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/criteria/channel.hpp>

namespace crashsweep::criteria {

void require_valid(const Channel& channel, std::size_t minimum_samples, const char* what) {
  if (!std::isfinite(channel.sample_rate_hz) || channel.sample_rate_hz <= 0.0) {
    throw std::invalid_argument(
        fmt::format("{}: sample rate must be positive, got {} Hz", what, channel.sample_rate_hz));
  }
  if (channel.values.size() < minimum_samples) {
    throw std::invalid_argument(fmt::format("{}: needs at least {} samples, got {}", what,
                                            minimum_samples, channel.values.size()));
  }
  for (std::size_t i = 0; i < channel.values.size(); ++i) {
    if (!std::isfinite(channel.values[i])) {
      throw std::invalid_argument(
          fmt::format("{}: sample {} at t = {} s is not finite", what, i, channel.time_at(i)));
    }
  }
}

void require_same_sampling(const Channel& a, const Channel& b, const char* what) {
  if (a.values.size() != b.values.size() || a.sample_rate_hz != b.sample_rate_hz ||
      a.start_time_s != b.start_time_s) {
    throw std::invalid_argument(
        fmt::format("{}: channels differ in sampling ({} samples at {} Hz from {} s against {} at "
                    "{} Hz from {} s)",
                    what, a.values.size(), a.sample_rate_hz, a.start_time_s, b.values.size(),
                    b.sample_rate_hz, b.start_time_s));
  }
}

Channel with_values(const Channel& like, std::vector<double> values) {
  return Channel{like.start_time_s, like.sample_rate_hz, std::move(values)};
}

}  // namespace crashsweep::criteria
