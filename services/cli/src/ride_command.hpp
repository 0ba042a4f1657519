#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace crashsweep::cli {

/// Options of `crashsweep ride` (the planar ride model, in-process).
struct RideOptions {
  std::filesystem::path manoeuvre;  ///< empty: thesis A1.4.1
  std::optional<double> duration_s;
  std::filesystem::path out_dir;  ///< empty: no files
  std::string method = "adams";   ///< or "bdf"
  std::string format = "table";
};

/// Runs the ride and returns its summary as JSON (status, simulated_s, cpu_s, steps,
/// max_constraint_drift_m, peak displacements and rotations of frame, trunk and head about
/// where the model had settled before the first input, CVODE statistics); writes ride.csv and
/// six SVG plots into out_dir if given. Throws datafile::DataFileError for a bad manoeuvre or
/// model file, std::invalid_argument for bad options.
nlohmann::ordered_json ride(const RideOptions& options);

/// Runs the command; returns the exit code (0 ok, 1 the integration failed, 2 invalid input).
int run_ride_command(const RideOptions& options, std::ostream& out, std::ostream& err);

}  // namespace crashsweep::cli
