#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace crashsweep::cli {

/// One line of a plot: its legend and its points.
struct PlotSeries {
  std::string label;
  std::vector<double> values;
};

/// Writes a line plot of `series` against `time_s` as an SVG file a browser or viewer opens:
/// axes with ticks and labels, a title, a legend. Throws std::runtime_error if the file cannot
/// be written, std::invalid_argument if a series' length differs from the time axis.
void write_svg_plot(const std::filesystem::path& path, const std::string& title,
                    const std::string& y_label, const std::vector<double>& time_s,
                    const std::vector<PlotSeries>& series);

}  // namespace crashsweep::cli
