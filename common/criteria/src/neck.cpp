#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/criteria/neck.hpp>

namespace crashsweep::criteria {
namespace {

// thesis Table 4-14 (after [17]); rows without a criterion text are the table's unnamed
// continuation lines and keep the criterion above them
constexpr std::array kTolerances{
    NeckTolerance{NeckLoad::kExtensionMoment, "volunteers", "no injury (static)", 23.7},
    NeckTolerance{NeckLoad::kExtensionMoment, "volunteers", "pain", 47.3},
    NeckTolerance{NeckLoad::kExtensionMoment, "volunteers", "no injury", 47.5},
    NeckTolerance{NeckLoad::kExtensionMoment, "cadavers", "AIS 2, ligamentous injury", 56.7},
    NeckTolerance{NeckLoad::kFlexionMoment, "volunteers", "pain", 59.7},
    NeckTolerance{NeckLoad::kFlexionMoment, "volunteers", "maximum voluntary loading", 87.8},
    NeckTolerance{NeckLoad::kFlexionMoment, "cadavers", "AIS 2 (no fractures)", 190.0},
    NeckTolerance{NeckLoad::kCompression, "cadavers", "bilateral facet dislocation", 1720.0},
    NeckTolerance{NeckLoad::kCompression, "cadavers", "compression injuries (4.8-5.9 kN)", 4800.0},
    NeckTolerance{NeckLoad::kTension, "volunteers", "no injury (static)", 1100.0},
    NeckTolerance{NeckLoad::kTension, "cadavers", "failure", 3100.0},
    NeckTolerance{NeckLoad::kShearAnteriorPosterior, "volunteers", "no injury", 845.0},
    NeckTolerance{NeckLoad::kShearAnteriorPosterior, "functional unit", "ligament rupture", 824.0},
    NeckTolerance{NeckLoad::kShearAnteriorPosterior, "functional unit", "odontoid fracture",
                  1500.0},
    NeckTolerance{NeckLoad::kShearAnteriorPosterior, "cadavers", "irreversible damage", 2000.0},
};

double peak_for(const NeckLoadPeaks& peaks, NeckLoad load) {
  switch (load) {
    case NeckLoad::kExtensionMoment:
      return peaks.extension_moment_nm;
    case NeckLoad::kFlexionMoment:
      return peaks.flexion_moment_nm;
    case NeckLoad::kCompression:
      return peaks.compression_n;
    case NeckLoad::kTension:
      return peaks.tension_n;
    case NeckLoad::kShearAnteriorPosterior:
      return peaks.shear_ap_n;
  }
  throw std::invalid_argument("unknown neck load");
}

}  // namespace

std::span<const NeckTolerance> neck_tolerances() { return kTolerances; }

std::string_view to_string(NeckLoad load) {
  switch (load) {
    case NeckLoad::kExtensionMoment:
      return "extension_moment";
    case NeckLoad::kFlexionMoment:
      return "flexion_moment";
    case NeckLoad::kCompression:
      return "compression";
    case NeckLoad::kTension:
      return "tension";
    case NeckLoad::kShearAnteriorPosterior:
      return "shear_ap";
  }
  return "unknown";
}

std::vector<NeckToleranceCheck> assess_neck(const NeckLoadPeaks& peaks) {
  std::vector<NeckToleranceCheck> checks;
  checks.reserve(kTolerances.size());
  for (const NeckTolerance& tolerance : kTolerances) {
    const double value = peak_for(peaks, tolerance.load);
    if (!std::isfinite(value) || value < 0.0) {
      throw std::invalid_argument(fmt::format("neck {} peak must be a finite magnitude, got {}",
                                              to_string(tolerance.load), value));
    }
    checks.push_back(NeckToleranceCheck{&tolerance, value, value >= tolerance.threshold_si});
  }
  return checks;
}

}  // namespace crashsweep::criteria
