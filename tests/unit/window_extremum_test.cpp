#include "window_extremum.hpp"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

namespace crashsweep::criteria::detail {
namespace {

TEST(WindowExtremum, EqualsBruteForceForEveryWindowAndLength) {
  std::mt19937_64 generator(7);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  for (std::size_t n = 1; n <= 40; ++n) {
    std::vector<double> values(n);
    for (double& v : values) v = value(generator);
    for (std::size_t window = 0; window <= n + 2; ++window) {
      const auto maxima = forward_window_maximum(values, window);
      const auto minima = forward_window_minimum(values, window);
      for (std::size_t i = 0; i < n; ++i) {
        const auto begin = values.begin() + static_cast<std::ptrdiff_t>(i);
        const auto end = values.begin() + static_cast<std::ptrdiff_t>(std::min(n, i + window + 1));
        ASSERT_EQ(maxima[i], *std::max_element(begin, end))
            << "n " << n << " window " << window << " i " << i;
        ASSERT_EQ(minima[i], *std::min_element(begin, end))
            << "n " << n << " window " << window << " i " << i;
      }
    }
  }
}

}  // namespace
}  // namespace crashsweep::criteria::detail
