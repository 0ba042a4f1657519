#pragma once

#include <span>
#include <string_view>
#include <vector>

namespace crashsweep::criteria {

/// The load a row of thesis Table 4-14 limits.
enum class NeckLoad {
  kExtensionMoment,
  kFlexionMoment,
  kCompression,
  kTension,
  kShearAnteriorPosterior
};

/// One row of thesis Table 4-14 (tolerance of the cervical spine), threshold in SI
/// (N m for moments, N for forces).
struct NeckTolerance {
  NeckLoad load;
  std::string_view test_objects;
  std::string_view criterion;
  double threshold_si;
};

/// Every row of Table 4-14 that names a criterion, in the table's order. Where the table gives a
/// range (compression injuries 4.8-5.9 kN) the row holds its lower end.
std::span<const NeckTolerance> neck_tolerances();

/// Peak loads of the upper neck, all positive magnitudes: moments in N m, forces in N.
struct NeckLoadPeaks {
  double extension_moment_nm = 0.0;
  double flexion_moment_nm = 0.0;
  double compression_n = 0.0;
  double tension_n = 0.0;
  double shear_ap_n = 0.0;
};

/// A row of Table 4-14 and whether the peak reached it.
struct NeckToleranceCheck {
  const NeckTolerance* tolerance = nullptr;
  double peak_si = 0.0;
  bool reached = false;
};

/// Checks peaks against every row of Table 4-14. Throws std::invalid_argument for a negative or
/// non-finite peak.
std::vector<NeckToleranceCheck> assess_neck(const NeckLoadPeaks& peaks);

/// Name of a load for reports ("extension_moment", ...).
std::string_view to_string(NeckLoad load);

}  // namespace crashsweep::criteria
