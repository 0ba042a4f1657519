#pragma once

// Range checks of scenario parameters. Private to crashsweep_sim.

#include <stdexcept>

#include <fmt/format.h>

namespace crashsweep::sim::detail {

/// Throws std::invalid_argument "WHAT VALUE UNIT is outside [LOW, HIGH] UNIT" unless the value
/// is in range (NaN is not).
inline void require_range(double value, double low, double high, const char* what,
                          const char* unit) {
  if (!(value >= low && value <= high)) {
    throw std::invalid_argument(
        fmt::format("{} {} {} is outside [{}, {}] {}", what, value, unit, low, high, unit));
  }
}

}  // namespace crashsweep::sim::detail
