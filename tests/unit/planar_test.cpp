// The planar ride model of thesis chapter 5 on CVODE: constraints that hold, energy that is
// kept when nothing dissipates it, a model that settles, joint reactions that carry the load,
// two integrators that agree, and refusals of bad model and manoeuvre files.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <crashsweep/datafile/toml_fields.hpp>
#include <crashsweep/planar/planar_system.hpp>
#include <crashsweep/planar/ride_simulation.hpp>

#include "temp_dir.hpp"

namespace crashsweep::planar {
namespace {

const RideModel& shipped_model() {
  static const RideModel model = RideModel::load(ride_data_dir() / "ride_model.toml");
  return model;
}

const RideResult& thesis_manoeuvre() {
  static const RideResult result = run_ride(shipped_model(), Manoeuvre::thesis_a1());
  return result;
}

const RideSample& sample_at(const RideResult& result, double t_s) {
  for (const auto& sample : result.samples) {
    if (std::abs(sample.time_s - t_s) < 1e-9) return sample;
  }
  throw std::out_of_range("no sample at that time");
}

std::string message_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const datafile::DataFileError& error) {
    return error.what();
  }
  return "";
}

TEST(RideModel, TheTablesAssembleAndTheJointsStayClosedFor20Seconds) {
  const RideResult& ride = thesis_manoeuvre();
  ASSERT_EQ(ride.status, "ok") << ride.message;
  EXPECT_NEAR(ride.simulated_s, 20.0, 1e-9);
  EXPECT_EQ(ride.samples.size(), 2001U);
  // the tables' rounding closes with a few hundredths of a millimetre
  EXPECT_LT(ride.assembly_correction_m, 1e-4);
  EXPECT_LT(ride.max_constraint_drift_m, 1e-6);
  EXPECT_NEAR(shipped_model().total_mass_kg(), 252.088, 1e-9);  // Table A1-4
}

TEST(RideModel, FromTheTableStateTheModelSettlesWithinThreeSeconds) {
  const RideSample& settled = sample_at(thesis_manoeuvre(), 3.0);
  EXPECT_LT(settled.v.lpNorm<Eigen::Infinity>(), 1e-3);
  // on its tyres and springs the machine sags a few centimetres under rider and weight
  const auto frame = static_cast<Eigen::Index>(3 * shipped_model().body_index("frame"));
  const double sag = shipped_model().bodies[static_cast<std::size_t>(frame / 3)].initial_q.y() -
                     settled.q[frame + 1];
  EXPECT_GT(sag, 0.01);
  EXPECT_LT(sag, 0.15);
}

TEST(RideModel, WithNothingToDissipateItTheEnergyIsKept) {
  RideModel model = shipped_model();
  model.remove_damping();
  Manoeuvre coast;
  coast.duration_s = 20.0;
  RideSettings tight;
  tight.relative_tolerance = 1e-7;
  tight.absolute_tolerance = 1e-9;
  const RideResult ride = run_ride(model, coast, tight);
  ASSERT_EQ(ride.status, "ok") << ride.message;
  const PlanarSystem system(model, coast);
  const double start = system.energy_j(ride.samples.front().q, ride.samples.front().v);
  double worst = 0.0;
  for (const auto& sample : ride.samples)
    worst = std::max(worst, std::abs(system.energy_j(sample.q, sample.v) - start));
  EXPECT_LT(worst / std::abs(start), 1e-4);
  // and something moves: the model is not at rest, the energy only sloshes
  EXPECT_GT(ride.samples.back().v.lpNorm<Eigen::Infinity>(), 1e-2);
}

TEST(RideModel, DuringSteadyAccelerationTheJointsCarryTheRidersInertialLoad) {
  // at 6.5 s the 3 m/s² launch has run 3.5 s and the model has settled into it
  const RideSample& steady = sample_at(thesis_manoeuvre(), 6.5);
  const RideModel& model = shipped_model();
  const PlanarSystem system(model, Manoeuvre::thesis_a1());
  double rider_kg = 0.0;
  for (const char* name : {"trunk", "upper_arm", "lower_arm", "neck", "head"})
    rider_kg += model.bodies[model.body_index(name)].mass_kg;
  // the rider's upper body stands on the hip and holds the grips: those two joints of the frame
  // push it forward with m a and up with m g
  Eigen::Vector2d carried = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < model.joints.size(); ++k) {
    if (model.joints[k].name == "hip" || model.joints[k].name == "wrist")
      carried += system.joint_reaction_on_j(k, steady.multipliers);
  }
  EXPECT_NEAR(carried.x(), rider_kg * 3.0, 0.01 * rider_kg * 3.0);
  EXPECT_NEAR(carried.y(), rider_kg * 9.80665, 0.005 * rider_kg * 9.80665);
  EXPECT_LT(steady.v.lpNorm<Eigen::Infinity>(), 1e-3);
}

TEST(RideModel, AdamsAndBdfAgree) {
  RideSettings bdf;
  bdf.method = RideSettings::Method::kBdf;
  const RideResult stiff = run_ride(shipped_model(), Manoeuvre::thesis_a1(), bdf);
  ASSERT_EQ(stiff.status, "ok") << stiff.message;
  const RideResult& adams = thesis_manoeuvre();
  ASSERT_EQ(stiff.samples.size(), adams.samples.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < adams.samples.size(); ++i)
    worst = std::max(worst, (adams.samples[i].q - stiff.samples[i].q).lpNorm<Eigen::Infinity>());
  // both at rel 1e-4, abs 1e-6: the histories agree to a fraction of a millimetre
  EXPECT_LT(worst, 5e-4);
}

TEST(RideModel, ABadManoeuvreFileIsRefusedNamingLineAndKey) {
  const testing::TempDir dir;
  const auto message = [&](const std::string& text) {
    const auto file = dir.write("manoeuvre.toml", text);
    return message_of([&] { (void)Manoeuvre::load(file); });
  };
  std::string text =
      message("duration_s = 20\n[[phase]]\nstart_s = 3\nend_s = 7\nacceleration_mps2 = 30\n");
  EXPECT_NE(text.find("manoeuvre.toml:5: phase: acceleration_mps2: must be in [-12, 8]"),
            std::string::npos)
      << text;
  text = message("[[phase]]\nstart_s = 3\nend_s = 2\nacceleration_mps2 = 1\n");
  EXPECT_NE(text.find(":3: phase: end_s: must be after start_s"), std::string::npos) << text;
  text = message(
      "[[phase]]\nstart_s = 3\nend_s = 7\nacceleration_mps2 = 1\n[[phase]]\nstart_s = 5\nend_s = "
      "8\nacceleration_mps2 = -2\nfront_share = 0.8\n");
  EXPECT_NE(text.find(":6: phase: start_s: phases must be in order"), std::string::npos) << text;
  text = message("[[phase]]\nstart_s = 1\nend_s = 2\nacceleration_mps2 = -3\nfront_share = 1.5\n");
  EXPECT_NE(text.find(":5: phase: front_share: must be in [0, 1]"), std::string::npos) << text;
  text = message("[[phase]]\nstart_s = 1\nend_s = 2\nthrottle = 1\n");
  EXPECT_NE(text.find(":4: phase: throttle: unknown key"), std::string::npos) << text;
  EXPECT_EQ(message("[[phase]]\nstart_s = 1\nend_s = 2\nacceleration_mps2 = 2\n"), "");
}

TEST(RideModel, ThePrintedTableA15JointIsRefusedAsOpen) {
  std::ifstream input(ride_data_dir() / "ride_model.toml");
  std::stringstream text;
  text << input.rdbuf();
  std::string model = text.str();
  const std::string fixed = "point_i_m = [-0.00337, -0.19297]";
  ASSERT_NE(model.find(fixed), std::string::npos);
  model.replace(model.find(fixed), fixed.size(), "point_i_m = [0.00337, 0.19297]");
  const testing::TempDir dir;
  const auto file = dir.write("ride.toml", model);
  const std::string message = message_of([&] { (void)RideModel::load(file); });
  EXPECT_NE(message.find("joint swing_arm_pivot: point_j_m: the joint is open by"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace crashsweep::planar
