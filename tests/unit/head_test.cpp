#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <crashsweep/criteria/head.hpp>
#include <crashsweep/criteria/units.hpp>

namespace crashsweep::criteria {
namespace {

TEST(SkullFracture, MatchesTheProbabilitiesTheThesisQuotes) {
  // thesis 4.1.7.3: HIC15 700 -> 31 %, HIC36 1000 -> 48 %
  EXPECT_NEAR(skull_fracture_probability(700.0), 0.31, 0.01);
  EXPECT_NEAR(skull_fracture_probability(1000.0), 0.48, 0.01);
  // the median of the log-normal is exp(μ)
  EXPECT_NEAR(skull_fracture_probability(std::exp(6.96352)), 0.5, 1e-12);
  EXPECT_EQ(skull_fracture_probability(0.0), 0.0);
  EXPECT_THROW(skull_fracture_probability(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

TEST(Gambit, OneAtEitherCriticalValueAlone) {
  const Channel linear{0.0, 10000.0, {0.0, from_g(250.0), 0.0, 0.0}};
  const Channel angular{0.0, 10000.0, {0.0, 0.0, 0.0, 25000.0}};
  const Peak result = gambit(linear, angular);
  EXPECT_NEAR(result.value, 1.0, 1e-12);
  EXPECT_NEAR(result.time_s, 0.0001, 1e-12);
}

TEST(Gambit, CombinesWithThe2point5Norm) {
  const Channel linear{0.0, 10000.0, {from_g(125.0)}};
  const Channel angular{0.0, 10000.0, {12500.0}};
  // [(0.5)^2.5 + (0.5)^2.5]^(1/2.5) = 0.5 · 2^0.4
  EXPECT_NEAR(gambit(linear, angular).value, 0.5 * std::pow(2.0, 0.4), 1e-12);
  EXPECT_THROW(gambit(linear, Channel{0.0, 5000.0, {1.0}}), std::invalid_argument);
}

TEST(Rotation, Table4_8Thresholds) {
  const RotationalAssessment quiet = assess_rotation(1000.0, 10.0, 0.010);
  EXPECT_FALSE(quiet.concussion_50_percent);
  EXPECT_FALSE(quiet.bridging_vein_rupture);
  EXPECT_FALSE(quiet.brain_surface_shearing);
  EXPECT_EQ(quiet.ommaya_ais, 0);

  // a short pulse is judged by its acceleration, a long one by the velocity it leaves
  EXPECT_TRUE(assess_rotation(1800.0, 10.0, 0.010).concussion_50_percent);
  EXPECT_FALSE(assess_rotation(1800.0, 10.0, 0.030).concussion_50_percent);
  EXPECT_TRUE(assess_rotation(500.0, 30.0, 0.030).concussion_50_percent);

  EXPECT_TRUE(assess_rotation(4500.0, 10.0, 0.010).bridging_vein_rupture);
  EXPECT_TRUE(assess_rotation(100.0, 70.0, 0.010).bridging_vein_rupture);
  EXPECT_TRUE(assess_rotation(2500.0, 10.0, 0.010).brain_surface_shearing);

  // Ommaya (general): above 30 rad/s the AIS follows α; at or below, only AIS 5 above 4500
  EXPECT_EQ(assess_rotation(1700.0, 40.0, 0.01).ommaya_ais, 2);
  EXPECT_EQ(assess_rotation(3000.0, 40.0, 0.01).ommaya_ais, 3);
  EXPECT_EQ(assess_rotation(3900.0, 40.0, 0.01).ommaya_ais, 4);
  EXPECT_EQ(assess_rotation(4500.0, 40.0, 0.01).ommaya_ais, 5);
  EXPECT_EQ(assess_rotation(4400.0, 20.0, 0.01).ommaya_ais, 0);
  EXPECT_EQ(assess_rotation(4600.0, 20.0, 0.01).ommaya_ais, 5);
  EXPECT_THROW(assess_rotation(-1.0, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace crashsweep::criteria
