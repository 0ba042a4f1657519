#pragma once

#include <filesystem>
#include <vector>

namespace crashsweep::planar {

/// One phase of a manoeuvre: from `start_s` to `end_s` the road drives the motorcycle at
/// `acceleration_mps2` (positive: the rear tyre pulls; negative: braking, `front_share` of it on
/// the front tyre).
struct ManoeuvrePhase {
  double start_s = 0.0;
  double end_s = 0.0;
  double acceleration_mps2 = 0.0;
  double front_share = 0.0;
};

/// Longitudinal inputs over time; outside every phase the motorcycle coasts.
struct Manoeuvre {
  std::vector<ManoeuvrePhase> phases;
  double duration_s = 20.0;

  /// Thesis A1.4.1: 3 s settling, 4 s accelerating (3 m/s²), 3 s settling, 3 s braking
  /// (5 m/s², 80 % front / 20 % rear), settling to 20 s. The thesis gives no magnitudes; these
  /// are a brisk sport-bike launch and a firm stop.
  static Manoeuvre thesis_a1();

  /// Reads a TOML file: optional `duration_s`, then `[[phase]]` tables with `start_s`, `end_s`,
  /// `acceleration_mps2` and (braking) `front_share`. Phases must be ordered, apart and inside
  /// the duration; acceleration in [-12, 8] m/s², front share in [0, 1]. Throws
  /// datafile::DataFileError naming file, line and key.
  static Manoeuvre load(const std::filesystem::path& path);

  /// The acceleration and front share at time `t_s` (a phase holds on [start, end)).
  [[nodiscard]] ManoeuvrePhase at(double t_s) const;
  /// Every time at which an input changes, sorted, inside (0, duration).
  [[nodiscard]] std::vector<double> switch_times() const;
};

}  // namespace crashsweep::planar
