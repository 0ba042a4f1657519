#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <crashsweep/criteria/clip.hpp>
#include <crashsweep/criteria/units.hpp>

#include "pulses.hpp"

namespace crashsweep::criteria {
namespace {

using testing::half_sine_mps2;
using testing::rectangle_mps2;

// the level a half-sine exceeds for 3 ms: A cos(3π / (2T)), T in ms
double half_sine_clip_g(double amplitude_g, double duration_ms) {
  return amplitude_g * std::cos(3.0 * std::numbers::pi / (2.0 * duration_ms));
}

TEST(Clip, HalfSineCumulativeAndContinuousMatchTheFormula) {
  for (const double duration_ms : {6.0, 10.0, 25.0}) {
    const Channel pulse = half_sine_mps2(120.0, duration_ms / 1000.0, 10000.0);
    const double expected = half_sine_clip_g(120.0, duration_ms);
    EXPECT_NEAR(to_g(clip_3ms(pulse)), expected, expected * 0.002) << duration_ms << " ms";
    EXPECT_NEAR(to_g(clip_continuous(pulse, 0.003)), expected, expected * 0.005)
        << duration_ms << " ms";
  }
}

TEST(Clip, CumulativeAddsSeparatePulsesContinuousDoesNot) {
  // two 2 ms rectangles of 100 g, 20 ms apart: 4 ms above 100 g in all, never 3 ms in a row
  Channel twice = rectangle_mps2(100.0, 0.002, 10000.0, 0.010);
  const Channel second = rectangle_mps2(100.0, 0.002, 10000.0, 0.030);
  for (std::size_t i = 0; i < twice.values.size(); ++i) twice.values[i] += second.values[i];
  EXPECT_NEAR(to_g(clip_3ms(twice)), 100.0, 1e-6);
  EXPECT_NEAR(to_g(clip_continuous(twice, 0.003)), 0.0, 1e-12);
}

TEST(Clip, RectangleLongerThan3msClipsAtItsHeight) {
  const Channel pulse = rectangle_mps2(70.0, 0.010, 10000.0);
  EXPECT_NEAR(to_g(clip_3ms(pulse)), 70.0, 1e-6);
  EXPECT_NEAR(to_g(clip_continuous(pulse, 0.003)), 70.0, 1e-9);
}

TEST(Clip, RefusesDurationsTheRecordCannotHold) {
  const Channel short_record{0.0, 10000.0, std::vector<double>(20, 1.0)};
  EXPECT_THROW(clip_3ms(short_record), std::invalid_argument);
  EXPECT_THROW(clip_continuous(short_record, 0.003), std::invalid_argument);
  EXPECT_THROW(clip_cumulative(half_sine_mps2(1.0, 0.01, 10000.0), -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace crashsweep::criteria
