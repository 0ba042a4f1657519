#pragma once

// Sliding-window extrema by the van Herk / Gil-Werman method: blocks of window + 1 samples, a
// running extremum from each block's start and from its end, and the extremum of [i, i + window]
// is the better of the suffix at i and the prefix at i + window. O(n), no branches on the data.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace crashsweep::criteria::detail {

/// result[i] = best of values[i .. min(i + window, n - 1)], where best(a, b) picks the extremum.
template <typename Best>
std::vector<double> forward_window_extremum(const std::vector<double>& values, std::size_t window,
                                            Best best) {
  const std::size_t n = values.size();
  const std::size_t block = window + 1;
  std::vector<double> prefix(n);
  for (std::size_t first = 0; first < n; first += block) {
    const std::size_t last = std::min(n, first + block) - 1;
    prefix[first] = values[first];
    for (std::size_t i = first + 1; i <= last; ++i) prefix[i] = best(prefix[i - 1], values[i]);
  }
  std::vector<double> result(n);  // the suffix extrema of each block, then the answer in place
  for (std::size_t first = 0; first < n; first += block) {
    const std::size_t last = std::min(n, first + block) - 1;
    result[last] = values[last];
    for (std::size_t i = last; i-- > first;) result[i] = best(result[i + 1], values[i]);
    // a window that ends inside its own block (the block's first sample, or the record's last
    // block) is the suffix alone; any other ends in the next block and adds that block's prefix
    for (std::size_t i = first; i <= last; ++i) {
      const std::size_t end = std::min(n - 1, i + window);
      if (end > last) result[i] = best(result[i], prefix[end]);
    }
  }
  return result;
}

inline std::vector<double> forward_window_maximum(const std::vector<double>& values,
                                                  std::size_t window) {
  return forward_window_extremum(values, window, [](double a, double b) { return std::max(a, b); });
}

inline std::vector<double> forward_window_minimum(const std::vector<double>& values,
                                                  std::size_t window) {
  return forward_window_extremum(values, window, [](double a, double b) { return std::min(a, b); });
}

}  // namespace crashsweep::criteria::detail
