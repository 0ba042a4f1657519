#include <cmath>

#include <gtest/gtest.h>

#include <crashsweep/sim/contact_law.hpp>
#include <crashsweep/sim/contact_table.hpp>

#include "temp_dir.hpp"

namespace crashsweep::sim {
namespace {

TEST(ContactLaw, CubicRampOfEquation6_1) {
  EXPECT_EQ(damping_ramp(-0.1), 0.0);
  EXPECT_EQ(damping_ramp(0.0), 0.0);
  EXPECT_DOUBLE_EQ(damping_ramp(0.5), 0.5);
  EXPECT_DOUBLE_EQ(damping_ramp(0.25), 0.0625 * 2.5);
  EXPECT_EQ(damping_ramp(1.0), 1.0);
  EXPECT_EQ(damping_ramp(3.0), 1.0);
}

TEST(ContactLaw, NormalForcePushesNeverPulls) {
  ContactLaw law;
  law.stiffness = 2.0e6;
  law.exponent = 1.5;
  law.damping_nspm = 100.0;
  law.damping_depth_m = 0.002;
  EXPECT_EQ(normal_force_n(law, 0.0, 5.0), 0.0);
  EXPECT_EQ(normal_force_n(law, -0.001, 5.0), 0.0);
  // K x^e + B S(x/d) dx/dt at x = d/2
  EXPECT_NEAR(normal_force_n(law, 0.001, 2.0), 2.0e6 * std::pow(0.001, 1.5) + 100.0 * 0.5 * 2.0,
              1e-9);
  // fast separation: damping would pull, the law clamps at zero
  EXPECT_EQ(normal_force_n(law, 1e-5, -100.0), 0.0);
}

TEST(ContactLaw, RegularisedFriction) {
  ContactLaw law;
  law.friction_coefficient = 0.5;
  law.friction_velocity_mps = 0.01;
  EXPECT_DOUBLE_EQ(friction_force_n(law, 100.0, 0.005), 25.0);
  EXPECT_DOUBLE_EQ(friction_force_n(law, 100.0, 2.0), 50.0);
}

TEST(ContactLaw, InvalidParametersAreRefused) {
  ContactLaw law;
  law.stiffness = -1.0;
  EXPECT_THROW(require_valid(law, "test"), std::invalid_argument);
  law.stiffness = 1.0;
  law.damping_depth_m = 0.0;
  EXPECT_THROW(require_valid(law, "test"), std::invalid_argument);
}

TEST(ContactTable, ShippedTableLoadsAndIsSymmetric) {
  const ContactTable table = ContactTable::load(model_data_dir() / "contact_laws.toml");
  EXPECT_EQ(&table.law("head", "rigid"), &table.law("rigid", "head"));
  EXPECT_GT(table.law("helmet", "road").stiffness, 0.0);
  EXPECT_THROW((void)table.law("head", "nothing"), std::out_of_range);
}

// the message of the refusal of `text`, which must name file and line
std::string refusal(const std::string& text) {
  const testing::TempDir dir;
  const auto file = dir.write("laws.toml", text);
  try {
    (void)ContactTable::load(file);
  } catch (const DataFileError& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

constexpr const char* kGoodPair =
    "[[pair]]\na = \"head\"\nb = \"rigid\"\nstiffness = 1e6\nexponent = 1.5\ndamping = 50.0\n"
    "damping_depth = 0.002\nfriction = 0.5\nfriction_velocity = 0.01\n";

TEST(ContactTable, CorruptedFilesAreRefusedWithLineAndKey) {
  std::string missing = kGoodPair;
  missing.replace(missing.find("exponent = 1.5\n"), 15, "");
  EXPECT_NE(refusal(missing).find("laws.toml:1: exponent: missing"), std::string::npos)
      << refusal(missing);

  std::string wrong_type = kGoodPair;
  wrong_type.replace(wrong_type.find("damping = 50.0"), 14, "damping = \"soft\"");
  EXPECT_NE(refusal(wrong_type).find("laws.toml:6: damping: expected a number"), std::string::npos);

  std::string unknown = std::string(kGoodPair) + "colour = 3\n";
  EXPECT_NE(refusal(unknown).find("laws.toml:10: colour: unknown key"), std::string::npos);

  std::string negative = kGoodPair;
  negative.replace(negative.find("stiffness = 1e6"), 15, "stiffness = -1e6");
  EXPECT_NE(refusal(negative).find("K >= 0"), std::string::npos);

  EXPECT_NE(refusal(std::string(kGoodPair) + kGoodPair).find("given twice"), std::string::npos);
  EXPECT_NE(refusal("[[pair]\n").find("laws.toml:1:"), std::string::npos);
}

}  // namespace
}  // namespace crashsweep::sim
