#include <crashsweep/criteria/colour_band.hpp>

namespace crashsweep::criteria {
namespace {

// thesis Table 7-1 footnotes
constexpr double kHicGreenBelow = 750.0;
constexpr double kHicYellowUpTo = 1000.0;
constexpr double kPeakGreenBelow_g = 250.0;
constexpr double kPeakYellowUpTo_g = 350.0;

ColourBand band(double value, double green_below, double yellow_up_to) {
  if (value < green_below) return ColourBand::kGreen;
  if (value <= yellow_up_to) return ColourBand::kYellow;
  return ColourBand::kRed;  // also NaN: comparisons above are false
}

}  // namespace

ColourBand hic_band(double hic) { return band(hic, kHicGreenBelow, kHicYellowUpTo); }

ColourBand peak_g_band(double peak_g) { return band(peak_g, kPeakGreenBelow_g, kPeakYellowUpTo_g); }

std::string_view to_string(ColourBand band) {
  switch (band) {
    case ColourBand::kGreen:
      return "green";
    case ColourBand::kYellow:
      return "yellow";
    case ColourBand::kRed:
      return "red";
  }
  return "red";
}

}  // namespace crashsweep::criteria
