// crashsweep: the command a user types. Results to stdout, logs and errors to stderr.
#include <iostream>

#include <CLI/CLI.hpp>

#include "criteria_command.hpp"
#include "exit_code.hpp"
#include "ride_command.hpp"
#include "simulate_command.hpp"

int main(int argc, char** argv) {
  using namespace crashsweep::cli;

  CLI::App app{"crashsweep: parametric crash studies of motorcyclists and pedestrians"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "crashsweep 0.1.0");

  // crashsweep criteria FILE.csv
  CriteriaOptions criteria;
  CLI::App* criteria_command = app.add_subcommand(
      "criteria",
      "Injury criteria (peak, 3 ms clip, HIC15/36, skull fracture risk) of a head or "
      "chest acceleration channel in a CSV file with a time column in s and either a "
      "or ax,ay,az");
  criteria_command->add_option("file", criteria.file, "CSV channel file")->required();
  criteria_command->add_option("--units", criteria.units, "unit of the acceleration columns")
      ->check(CLI::IsMember({"g", "m/s2"}))
      ->capture_default_str();
  criteria_command->add_option("--cfc", criteria.cfc, "SAE J211 channel frequency class, or none")
      ->check(CLI::IsMember({"1000", "600", "180", "60", "none"}))
      ->capture_default_str();
  criteria_command->add_option("--format", criteria.format, "output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();

  // crashsweep simulate --scenario ...
  SimulateOptions simulate;
  CLI::App* simulate_command =
      app.add_subcommand("simulate", "Run one case in-process on ODE and print its criteria");
  simulate_command->add_option("--scenario", simulate.scenario, "scenario")
      ->required()
      ->check(CLI::IsMember({"head-drop", "helmet-drop", "ptw-frontal", "pedestrian"}));
  simulate_command->add_option("--drop-height-m", simulate.drop_height_m,
                               "free-fall height onto the anvil, m");
  simulate_command->add_option("--impact-speed-mps", simulate.impact_speed_mps,
                               "speed at contact, m/s");
  simulate_command
      ->add_option("--orientation", simulate.orientation, "side of the head that meets the anvil")
      ->check(CLI::IsMember({"frontal", "lateral", "occipital", "crown"}))
      ->capture_default_str();
  simulate_command->add_option("--ptw-kph", simulate.ptw_kph,
                               "motorcycle speed, km/h (default 50)");
  simulate_command->add_option("--vehicle-kph", simulate.vehicle_kph,
                               "opposing vehicle speed, km/h (default 30; pedestrian 40)");
  simulate_command->add_option("--vehicle", simulate.vehicle,
                               "vehicle file in the model data (van, estate; none)");
  simulate_command->add_option("--helmet", simulate.helmet, "helmet (default on; pedestrian off)")
      ->check(CLI::IsMember({"on", "off"}));
  simulate_command->add_option("--vehicle-braking-g", simulate.vehicle_braking_g,
                               "vehicle braking from the first contact, g (default 0.8)");
  simulate_command->add_option("--ptw-braking-g", simulate.ptw_braking_g,
                               "motorcycle braking from the start, g (default 0)");
  simulate_command->add_option("--offset-m", simulate.offset_m,
                               "vehicle moved to its right, toward the A-pillar, m (default 0)");
  simulate_command->add_option("--joint-damping", simulate.joint_damping,
                               "every joint's damping, N m s/rad (default 0.2, thesis Table 6-6)");
  simulate_command->add_option("--contact-damping", simulate.contact_damping,
                               "head and flesh against the vehicle, N s/m");
  simulate_command->add_option("--thorax-contact-damping", simulate.thorax_contact_damping,
                               "thorax against the vehicle, N s/m");
  simulate_command->add_option("--step-s", simulate.step_s, "fixed ODE step and sensor interval, s")
      ->capture_default_str();
  simulate_command->add_option("--duration-s", simulate.duration_s,
                               "simulated time limit, s (default 0.04 for drops, 5 for crashes)");
  simulate_command->add_option("--channels", simulate.channels_dir,
                               "write the sensor channels as CSV here");
  simulate_command->add_option("--format", simulate.format, "output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();

  // crashsweep ride [--manoeuvre FILE] ...
  RideOptions ride_options;
  CLI::App* ride_command = app.add_subcommand(
      "ride", "The planar ride model of the thesis (chapter 5, appendix A1) through a manoeuvre");
  ride_command->add_option("--manoeuvre", ride_options.manoeuvre,
                           "TOML file of [[phase]] start_s, end_s, acceleration_mps2, front_share "
                           "(default: the thesis's A1.4.1)");
  ride_command->add_option("--duration-s", ride_options.duration_s,
                           "simulated time, s (default 20)");
  ride_command->add_option("--out", ride_options.out_dir,
                           "write ride.csv and the six plots of thesis Figures A2-A7 (SVG) here");
  ride_command->add_option("--method", ride_options.method, "CVODE method")
      ->check(CLI::IsMember({"adams", "bdf"}))
      ->capture_default_str();
  ride_command->add_option("--format", ride_options.format, "output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitInvalidInput;
  }

  if (criteria_command->parsed()) return run_criteria(criteria, std::cout, std::cerr);
  if (simulate_command->parsed()) return run_simulate(simulate, std::cout, std::cerr);
  if (ride_command->parsed()) return run_ride_command(ride_options, std::cout, std::cerr);
  return kExitInvalidInput;
}
