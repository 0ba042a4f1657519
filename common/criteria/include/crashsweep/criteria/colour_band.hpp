#pragma once

#include <string_view>

namespace crashsweep::criteria {

/// The traffic-light bands of thesis Table 7-1.
enum class ColourBand { kGreen, kYellow, kRed };

/// HIC: green below 750, yellow up to and including 1000, red above. NaN is red.
ColourBand hic_band(double hic);

/// Peak resultant in g: green below 250, yellow up to and including 350, red above. NaN is red.
ColourBand peak_g_band(double peak_g);

/// "green", "yellow" or "red".
std::string_view to_string(ColourBand band);

}  // namespace crashsweep::criteria
