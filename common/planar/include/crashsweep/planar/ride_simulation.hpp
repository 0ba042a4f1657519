#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <crashsweep/planar/manoeuvre.hpp>
#include <crashsweep/planar/ride_model.hpp>

namespace crashsweep::planar {

/// How CVODE integrates (thesis A1: MATLAB's ode113, rel 1e-4, abs 1e-6, max step 2 ms here).
struct RideSettings {
  enum class Method { kAdams, kBdf };
  Method method = Method::kAdams;  ///< Adams-Moulton (ode113's family) or BDF (stiff)
  double relative_tolerance = 1e-4;
  double absolute_tolerance = 1e-6;
  double max_step_s = 2e-3;
  double output_interval_s = 0.01;  ///< samples of the time histories (100 Hz)
};

/// One sample of the time histories: coordinates, velocities and accelerations of every body.
struct RideSample {
  double time_s = 0.0;
  Eigen::VectorXd q;
  Eigen::VectorXd v;
  Eigen::VectorXd a;
  Eigen::VectorXd multipliers;
};

struct RideStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
};

struct RideResult {
  std::string status = "ok";  ///< "ok" or "failed" (CVODE could not go on)
  std::string message;
  std::vector<RideSample> samples;
  RideStatistics statistics;
  double simulated_s = 0.0;
  double max_constraint_drift_m = 0.0;  ///< largest |C| of a position constraint over the samples
  double assembly_correction_m = 0.0;  ///< how far the file's coordinates moved to close the joints
};

/// Integrates the model through the manoeuvre with CVODE from the file's initial coordinates at
/// rest (first moved onto the constraints, see PlanarSystem::assemble), restarting at every
/// change of input. Throws std::invalid_argument for settings out of
/// range (tolerances in (0, 1), max step and interval positive), std::runtime_error if SUNDIALS
/// cannot be set up.
RideResult run_ride(const RideModel& model, const Manoeuvre& manoeuvre,
                    const RideSettings& settings = RideSettings{});

}  // namespace crashsweep::planar
