#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace crashsweep::cli {
namespace {

constexpr double kWidth = 800.0;
constexpr double kHeight = 400.0;
constexpr double kLeft = 80.0;
constexpr double kRight = 20.0;
constexpr double kTop = 40.0;
constexpr double kBottom = 50.0;
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};

// a round step for about five ticks over `span`
double tick_step(double span) {
  const double raw = span / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * magnitude >= raw) return factor * magnitude;
  }
  return 10.0 * magnitude;
}

}  // namespace

void write_svg_plot(const std::filesystem::path& path, const std::string& title,
                    const std::string& y_label, const std::vector<double>& time_s,
                    const std::vector<PlotSeries>& series) {
  if (time_s.size() < 2) throw std::invalid_argument("a plot needs two points at least");
  double low = 0.0;
  double high = 0.0;
  bool first = true;
  for (const auto& one : series) {
    if (one.values.size() != time_s.size())
      throw std::invalid_argument("plot series " + one.label + " does not match the time axis");
    for (const double value : one.values) {
      low = first ? value : std::min(low, value);
      high = first ? value : std::max(high, value);
      first = false;
    }
  }
  if (high - low < 1e-12) {
    low -= 1.0;
    high += 1.0;
  }
  const double margin = 0.05 * (high - low);
  low -= margin;
  high += margin;
  const double t0 = time_s.front();
  const double t1 = time_s.back();
  const auto x_of = [&](double t) {
    return kLeft + (t - t0) / (t1 - t0) * (kWidth - kLeft - kRight);
  };
  const auto y_of = [&](double v) {
    return kTop + (high - v) / (high - low) * (kHeight - kTop - kBottom);
  };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n<text x=\"{2}\" y=\"22\" font-size=\"15\" "
      "text-anchor=\"middle\">{3}</text>\n",
      kWidth, kHeight, kWidth / 2.0, title);
  // axes, ticks, grid
  svg += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n",
      kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom);
  const double t_step = tick_step(t1 - t0);
  const auto first_t = static_cast<long>(std::ceil(t0 / t_step));
  for (long tick = first_t; static_cast<double>(tick) * t_step <= t1 + 1e-9; ++tick) {
    const double t = static_cast<double>(tick) * t_step;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>\n<text "
        "x=\"{0:.1f}\" "
        "y=\"{3}\" text-anchor=\"middle\">{4:g}</text>\n",
        x_of(t), kTop, kHeight - kBottom, kHeight - kBottom + 16, t);
  }
  const double v_step = tick_step(high - low);
  const auto first_v = static_cast<long>(std::ceil(low / v_step));
  for (long tick = first_v; static_cast<double>(tick) * v_step <= high + 1e-12; ++tick) {
    const double v = static_cast<double>(tick) * v_step;
    svg += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>\n<text "
        "x=\"{3}\" "
        "y=\"{4:.1f}\" text-anchor=\"end\">{5:.4g}</text>\n",
        kLeft, y_of(v), kWidth - kRight, kLeft - 6, y_of(v) + 4, tick == 0 ? 0.0 : v);
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">time (s)</text>\n",
                     kWidth / 2.0, kHeight - 12);
  svg += fmt::format(
      "<text x=\"18\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 18 "
      "{0})\">{1}</text>\n",
      kHeight / 2.0, y_label);
  // the lines, and a legend
  for (std::size_t s = 0; s < series.size(); ++s) {
    std::string points;
    for (std::size_t i = 0; i < time_s.size(); ++i)
      points += fmt::format("{:.1f},{:.1f} ", x_of(time_s[i]), y_of(series[s].values[i]));
    const char* colour = kColours[s % 4];
    svg +=
        fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" points=\"{}\"/>\n",
                    colour, points);
    svg += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" "
        "stroke-width=\"2\"/>\n<text "
        "x=\"{4}\" y=\"{5}\">{6}</text>\n",
        kWidth - kRight - 150, kTop + 16 + 16.0 * static_cast<double>(s), kWidth - kRight - 125,
        colour, kWidth - kRight - 120, kTop + 20 + 16.0 * static_cast<double>(s), series[s].label);
  }
  svg += "</svg>\n";
  std::ofstream out(path);
  out << svg;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace crashsweep::cli
