#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <crashsweep/criteria/hic.hpp>
#include <crashsweep/criteria/units.hpp>

#include "pulses.hpp"

namespace crashsweep::criteria {
namespace {

using testing::half_sine_mps2;
using testing::rectangle_mps2;

// analytic half-sine HIC while the optimal window 0.67 T fits: 0.4146 A^2.5 T
double half_sine_hic(double amplitude_g, double duration_s) {
  return 0.4146 * std::pow(amplitude_g, 2.5) * duration_s;
}

// HIC of a half-sine when the window limit W is shorter than the optimal window: the window
// centred on the peak, integral (T/π)[cos(π ti/T) - cos(π tf/T)] (thesis eq. 4-14)
double clipped_half_sine_hic(double amplitude_g, double duration_s, double window_s) {
  const double ti = duration_s / 2.0 - window_s / 2.0;
  const double tf = duration_s / 2.0 + window_s / 2.0;
  const double integral =
      amplitude_g * duration_s / std::numbers::pi *
      (std::cos(std::numbers::pi * ti / duration_s) - std::cos(std::numbers::pi * tf / duration_s));
  return window_s * std::pow(integral / window_s, 2.5);
}

// every pair of samples, the textbook way
HicResult brute_force_hic(const Channel& channel, double window_s) {
  const double dt = channel.interval_s();
  const auto window = static_cast<std::size_t>(std::floor(window_s / dt + 1e-9));
  HicResult best;
  for (std::size_t i = 0; i < channel.values.size(); ++i) {
    double integral = 0.0;
    for (std::size_t j = i + 1; j < channel.values.size() && j - i <= window; ++j) {
      integral += 0.5 * (to_g(channel.values[j - 1]) + to_g(channel.values[j])) * dt;
      if (integral <= 0.0) continue;
      const double duration = static_cast<double>(j - i) * dt;
      const double value = duration * std::pow(integral / duration, 2.5);
      if (value > best.value) best = HicResult{value, channel.time_at(i), channel.time_at(j)};
    }
  }
  return best;
}

TEST(Hic, HalfSine100gOver10msIs414point6) {
  const Channel pulse = half_sine_mps2(100.0, 0.010, 10000.0);
  EXPECT_NEAR(half_sine_hic(100.0, 0.010), 414.6, 0.05);
  EXPECT_NEAR(hic15(pulse).value, 414.6, 414.6 * 0.005);
  EXPECT_NEAR(hic36(pulse).value, 414.6, 414.6 * 0.005);
}

TEST(Hic, HalfSineWindowIsCentredOnThePeakAndTwoThirdsLong) {
  const HicResult result = hic15(half_sine_mps2(100.0, 0.010, 10000.0, 0.010));
  EXPECT_NEAR(0.5 * (result.t1_s + result.t2_s), 0.015, 1e-4);
  EXPECT_NEAR(result.t2_s - result.t1_s, 0.0067, 3e-4);
}

TEST(Hic, HalfSine50gOver40msMatchesBothWindowLimits) {
  const Channel pulse = half_sine_mps2(50.0, 0.040, 10000.0);
  EXPECT_NEAR(half_sine_hic(50.0, 0.040), 293.2, 0.05);
  EXPECT_NEAR(clipped_half_sine_hic(50.0, 0.040, 0.015), 229.1, 0.05);
  EXPECT_NEAR(hic36(pulse).value, 293.2, 293.2 * 0.005);
  EXPECT_NEAR(hic15(pulse).value, 229.1, 229.1 * 0.005);
  const HicResult clipped = hic15(pulse);
  EXPECT_NEAR(clipped.t2_s - clipped.t1_s, 0.015, 1e-9);
}

TEST(Hic, RectangleIsAmplitudeToThe2point5TimesDuration) {
  const Channel pulse = rectangle_mps2(80.0, 0.010, 10000.0);
  EXPECT_NEAR(hic15(pulse).value, std::pow(80.0, 2.5) * 0.010, 1e-6 * std::pow(80.0, 2.5));
  // a 20 ms rectangle: HIC15 is limited by the window, HIC36 by the pulse
  const Channel longer = rectangle_mps2(60.0, 0.020, 10000.0);
  EXPECT_NEAR(hic15(longer).value, std::pow(60.0, 2.5) * 0.015, 1e-6 * std::pow(60.0, 2.5));
  EXPECT_NEAR(hic36(longer).value, std::pow(60.0, 2.5) * 0.020, 1e-6 * std::pow(60.0, 2.5));
}

TEST(Hic, QuietChannelHasZeroHic) {
  const Channel zero{0.5, 10000.0, std::vector<double>(1000, 0.0)};
  const HicResult result = hic15(zero);
  EXPECT_EQ(result.value, 0.0);
  EXPECT_EQ(result.t1_s, 0.5);
}

TEST(Hic, PrunedSearchEqualsEveryPairOnRandomPulseTrains) {
  std::mt19937_64 generator(20261212);
  std::uniform_real_distribution<double> amplitude(5.0, 200.0);
  std::uniform_real_distribution<double> duration(0.001, 0.030);
  std::uniform_real_distribution<double> start(0.0, 0.150);
  std::normal_distribution<double> noise(0.0, 2.0);
  for (int trial = 0; trial < 12; ++trial) {
    Channel channel{0.0, 10000.0, std::vector<double>(2001, 0.0)};
    for (int pulse = 0; pulse < 3; ++pulse) {
      const Channel one = half_sine_mps2(amplitude(generator), duration(generator), 10000.0,
                                         start(generator), 0.200);
      for (std::size_t i = 0; i < channel.values.size(); ++i) channel.values[i] += one.values[i];
    }
    for (double& value : channel.values) value = std::abs(value + from_g(noise(generator)));
    for (const double window : {0.015, 0.036}) {
      const HicResult fast = hic(channel, window);
      const HicResult slow = brute_force_hic(channel, window);
      EXPECT_NEAR(fast.value, slow.value, 1e-9 * slow.value)
          << "trial " << trial << " window " << window;
      EXPECT_DOUBLE_EQ(fast.t1_s, slow.t1_s);
      EXPECT_DOUBLE_EQ(fast.t2_s, slow.t2_s);
    }
  }
}

TEST(Hic, RefusesBadInput) {
  EXPECT_THROW(hic(half_sine_mps2(10.0, 0.01, 10000.0), 0.0), std::invalid_argument);
  EXPECT_THROW(hic(Channel{0.0, 10000.0, {1.0}}, 0.015), std::invalid_argument);
  EXPECT_THROW(
      hic(Channel{0.0, 10000.0, {1.0, std::numeric_limits<double>::quiet_NaN(), 2.0}}, 0.015),
      std::invalid_argument);
  EXPECT_THROW(hic(Channel{0.0, 0.0, {1.0, 2.0}}, 0.015), std::invalid_argument);
}

}  // namespace
}  // namespace crashsweep::criteria
