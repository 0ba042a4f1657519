#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/criteria/hic.hpp>
#include <crashsweep/criteria/units.hpp>

#include "window_extremum.hpp"

namespace crashsweep::criteria {
namespace {

// relative slack of the pruning bound: a window can be missed only if it beats the best found
// by less than this
constexpr double kBoundSlack = 1e-12;

// best window so far, kept as HIC² = S^5 / Δ^3 so that the inner loop needs no pow()
struct Search {
  const std::vector<double>& cumulative;  // ∫ a dt in g·s from the first sample
  double interval_s = 0.0;
  std::size_t window_samples = 0;
  double best_squared = 0.0;
  std::size_t best_start = 0;
  std::size_t best_end = 0;

  void consider(std::size_t start, std::size_t end) {
    const double integral = cumulative[end] - cumulative[start];
    if (integral <= 0.0) return;
    const double duration = static_cast<double>(end - start) * interval_s;
    const double integral_squared = integral * integral;
    const double value_squared =
        integral_squared * integral_squared * integral / (duration * duration * duration);
    if (value_squared > best_squared) {
      best_squared = value_squared;
      best_start = start;
      best_end = end;
    }
  }

  void scan_from(std::size_t start) {
    const std::size_t last = std::min(cumulative.size() - 1, start + window_samples);
    for (std::size_t end = start + 1; end <= last; ++end) consider(start, end);
  }
};

}  // namespace

HicResult hic(const Channel& acceleration_mps2, double max_window_s) {
  if (!std::isfinite(max_window_s) || max_window_s <= 0.0) {
    throw std::invalid_argument(
        fmt::format("HIC window limit must be positive, got {} s", max_window_s));
  }
  require_valid(acceleration_mps2, 2, "HIC input");
  const std::size_t n = acceleration_mps2.values.size();
  const double interval_s = acceleration_mps2.interval_s();
  // a window of exactly max_window_s must count although the division rounds
  const auto window_samples = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::floor(max_window_s / interval_s + 1e-9)));

  std::vector<double> acceleration_g(n);
  std::transform(acceleration_mps2.values.begin(), acceleration_mps2.values.end(),
                 acceleration_g.begin(), to_g);
  std::vector<double> cumulative(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    cumulative[i] =
        cumulative[i - 1] + 0.5 * (acceleration_g[i - 1] + acceleration_g[i]) * interval_s;
  }

  Search search{cumulative, interval_s, window_samples};

  // a good first answer cheaply: windows of every width centred on the peak
  const auto peak_index = static_cast<std::size_t>(
      std::max_element(acceleration_g.begin(), acceleration_g.end()) - acceleration_g.begin());
  for (std::size_t width = 1; width <= window_samples; ++width) {
    const std::size_t start = peak_index >= width / 2 ? peak_index - width / 2 : 0;
    const std::size_t end = std::min(n - 1, start + width);
    if (end > start) search.consider(start, end);
  }

  // then every start whose bound can still win. For a window from `start`, with a_max the
  // largest acceleration and S_max the largest integral reachable within the limit:
  // S <= a_max Δ gives Δ >= S / a_max, so HIC = S^2.5 / Δ^1.5 <= S a_max^1.5 <= S_max a_max^1.5
  const std::vector<double> maximum_ahead =
      detail::forward_window_maximum(acceleration_g, window_samples);
  const std::vector<double> integral_ahead =
      detail::forward_window_maximum(cumulative, window_samples);
  for (std::size_t start = 0; start + 1 < n; ++start) {
    const double a_max = maximum_ahead[start];
    const double s_max = integral_ahead[start] - cumulative[start];
    if (a_max <= 0.0 || s_max <= 0.0) continue;
    // the slack keeps rounding from reopening starts that can at best tie
    if (s_max * s_max * a_max * a_max * a_max <= search.best_squared * (1.0 + kBoundSlack))
      continue;
    search.scan_from(start);
  }

  if (search.best_squared <= 0.0) {
    return HicResult{0.0, acceleration_mps2.start_time_s, acceleration_mps2.start_time_s};
  }
  return HicResult{std::sqrt(search.best_squared), acceleration_mps2.time_at(search.best_start),
                   acceleration_mps2.time_at(search.best_end)};
}

}  // namespace crashsweep::criteria
