#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/criteria/clip.hpp>

#include "window_extremum.hpp"

namespace crashsweep::criteria {
namespace {

constexpr int kBisectionSteps = 80;

void require_duration(const Channel& channel, double duration_s, const char* what) {
  require_valid(channel, 2, what);
  if (!std::isfinite(duration_s) || duration_s <= 0.0) {
    throw std::invalid_argument(
        fmt::format("{}: duration must be positive, got {} s", what, duration_s));
  }
  if (duration_s > channel.duration_s() * (1.0 + 1e-9)) {
    throw std::invalid_argument(fmt::format("{}: duration {} s is longer than the record ({} s)",
                                            what, duration_s, channel.duration_s()));
  }
}

// time in s that the piecewise-linear signal spends above `level` on segment [i, i + 1]
double segment_time_above(double left, double right, double level, double interval_s) {
  if (left > level && right > level) return interval_s;
  if (left <= level && right <= level) return 0.0;
  const double high = std::max(left, right);
  return (high - level) / std::abs(right - left) * interval_s;
}

}  // namespace

double clip_cumulative(const Channel& channel, double duration_s) {
  require_duration(channel, duration_s, "cumulative clip");
  const std::vector<double>& v = channel.values;
  const double interval_s = channel.interval_s();
  double low = *std::min_element(v.begin(), v.end());
  double high = *std::max_element(v.begin(), v.end());

  // segments that can still be above the level; the list shrinks as `low` rises
  std::vector<std::size_t> active(v.size() - 1);
  for (std::size_t i = 0; i < active.size(); ++i) active[i] = i;

  for (int step = 0; step < kBisectionSteps && high - low > 0.0; ++step) {
    const double level = 0.5 * (low + high);
    if (level <= low || level >= high) break;  // no representable midpoint left
    double time_above = 0.0;
    for (const std::size_t i : active) {
      time_above += segment_time_above(v[i], v[i + 1], level, interval_s);
    }
    if (time_above >= duration_s) {
      low = level;
      std::erase_if(active, [&](std::size_t i) { return std::max(v[i], v[i + 1]) <= low; });
    } else {
      high = level;
    }
  }
  return low;
}

double clip_continuous(const Channel& channel, double duration_s) {
  require_duration(channel, duration_s, "continuous clip");
  const std::vector<double>& v = channel.values;
  const auto window = static_cast<std::size_t>(std::ceil(duration_s / channel.interval_s() - 1e-9));
  // the largest of the minima over window + 1 samples
  if (window >= v.size()) return *std::min_element(v.begin(), v.end());
  const std::vector<double> minima = detail::forward_window_minimum(v, window);
  const double best =
      *std::max_element(minima.begin(), minima.end() - static_cast<std::ptrdiff_t>(window));
  return best;
}

}  // namespace crashsweep::criteria
