#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace crashsweep::cli {

/// Options of `crashsweep simulate` (one case, in-process, no DDS).
struct SimulateOptions {
  std::string scenario;                    ///< "head-drop" or "helmet-drop"
  std::optional<double> drop_height_m;     ///< free fall onto the anvil
  std::optional<double> impact_speed_mps;  ///< or the speed at contact
  std::string orientation = "frontal";
  double step_s = 1e-4;
  double duration_s = 0.040;
  std::filesystem::path channels_dir;  ///< empty: no channel files
  std::string format = "table";
};

/// The case's result as JSON: status, message, criteria of the head channel (CFC 1000), impact
/// kinematics, simulated_s, cpu_s. Throws std::invalid_argument for invalid options.
nlohmann::ordered_json simulate(const SimulateOptions& options);

/// Runs the command; returns the exit code (0 ok, 1 the case diverged, 2 invalid options).
int run_simulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace crashsweep::cli
