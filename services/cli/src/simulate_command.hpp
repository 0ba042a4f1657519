#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace crashsweep::cli {

/// Options of `crashsweep simulate` (one case, in-process, no DDS).
struct SimulateOptions {
  std::string scenario;  ///< "head-drop", "helmet-drop", "ptw-frontal" or "pedestrian"
  // drops
  std::optional<double> drop_height_m;     ///< free fall onto the anvil
  std::optional<double> impact_speed_mps;  ///< or the speed at contact
  std::string orientation = "frontal";
  // crashes (defaults: those of sim::CrashCase)
  std::optional<double> ptw_kph;
  std::optional<double> vehicle_kph;
  std::optional<std::string> vehicle;
  std::optional<std::string> helmet;  ///< "on" or "off"
  std::optional<double> vehicle_braking_g;
  std::optional<double> ptw_braking_g;
  std::optional<double> offset_m;
  std::optional<double> joint_damping;
  std::optional<double> contact_damping;
  std::optional<double> thorax_contact_damping;
  // both
  double step_s = 1e-4;
  std::optional<double> duration_s;    ///< default 0.04 s for drops, 5 s for crashes
  std::filesystem::path channels_dir;  ///< empty: no channel files
  std::string format = "table";
};

/// The case's result as JSON: status, message, criteria of the head channel (CFC 1000), impact
/// kinematics, simulated_s, cpu_s. Throws std::invalid_argument for invalid options.
nlohmann::ordered_json simulate(const SimulateOptions& options);

/// Runs the command; returns the exit code (0 ok, 1 the case diverged, 2 invalid options).
int run_simulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace crashsweep::cli
