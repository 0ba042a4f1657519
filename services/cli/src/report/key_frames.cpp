#include "key_frames.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "markup_text.hpp"

namespace crashsweep::cli {
namespace {

using Point = Eigen::Vector2d;

// the frame at or before `time_s`
std::size_t frame_at(const sim::PoseRecording& recording, double time_s) {
  const auto after =
      std::upper_bound(recording.times_s.begin(), recording.times_s.end(), time_s + 1e-9);
  return after == recording.times_s.begin()
             ? 0
             : static_cast<std::size_t>(after - recording.times_s.begin()) - 1;
}

// points on a shape's surface (corners of a box, rings round a capsule's caps or a sphere) in
// its own frame: their projection's hull is its outline
std::vector<Eigen::Vector3d> outline_points(const sim::RecordedShape& shape) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d& size = shape.size_m;
  if (shape.kind == sim::RecordedShape::Kind::kBox) {
    for (const double x : {-0.5, 0.5})
      for (const double y : {-0.5, 0.5})
        for (const double z : {-0.5, 0.5})
          points.emplace_back(x * size.x(), y * size.y(), z * size.z());
    return points;
  }
  const double radius = size.x();
  const double half_length =
      shape.kind == sim::RecordedShape::Kind::kCapsule ? 0.5 * size.y() : 0.0;
  // three great circles round each cap's centre cover every view direction well enough
  constexpr int kSteps = 24;
  for (const double end : {-half_length, half_length}) {
    for (int k = 0; k < kSteps; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kSteps;
      const double c = radius * std::cos(angle);
      const double s = radius * std::sin(angle);
      points.emplace_back(c, s, end);
      points.emplace_back(c, 0.0, end + s);
      points.emplace_back(0.0, c, end + s);
    }
  }
  return points;
}

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// the convex hull (Andrew's monotone chain), counter-clockwise
std::vector<Point> hull(std::vector<Point> points) {
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  std::vector<Point> chain(2 * points.size());
  std::size_t k = 0;
  for (const Point& p : points) {
    while (k >= 2 && cross(chain[k - 2], chain[k - 1], p) <= 0.0) --k;
    chain[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(chain[k - 2], chain[k - 1], points[i]) <= 0.0) --k;
    chain[k++] = points[i];
  }
  chain.resize(k - 1);
  return chain;
}

const char* fill_of(const std::string& group) {
  if (group == "vehicle") return "#8ea3b8";
  if (group == "ptw") return "#c0392b";
  if (group == "helmet") return "#333840";
  return "#e0b48c";
}

}  // namespace

std::string key_frames_svg(const sim::PoseRecording& recording,
                           const std::vector<KeyMoment>& moments, KeyView view) {
  if (recording.frame_count() == 0 || recording.shapes.empty())
    throw std::invalid_argument("key frames need a recording with frames and shapes");
  if (moments.empty()) throw std::invalid_argument("key frames need at least one moment");
  const std::size_t shapes = recording.shapes.size();
  // every panel's outlines, in metres on the view's plane
  std::vector<std::vector<std::vector<Point>>> panels;
  std::vector<Point> lows;
  std::vector<Point> highs;
  for (const KeyMoment& moment : moments) {
    const std::size_t frame = frame_at(recording, moment.time_s);
    std::vector<std::vector<Point>> outlines;
    Point low = Point::Constant(1e9);
    Point high = Point::Constant(-1e9);
    for (std::size_t s = 0; s < shapes; ++s) {
      const double* pose = &recording.poses[(frame * shapes + s) * 7];
      const Eigen::Vector3d position(pose[0], pose[1], pose[2]);
      const Eigen::Quaterniond rotation(pose[3], pose[4], pose[5], pose[6]);
      std::vector<Point> projected;
      for (const Eigen::Vector3d& local : outline_points(recording.shapes[s])) {
        const Eigen::Vector3d world = position + rotation.normalized() * local;
        projected.emplace_back(world.x(), view == KeyView::kSide ? world.z() : world.y());
      }
      outlines.push_back(hull(std::move(projected)));
      // the view is framed on the rider and the motorcycle, not the whole vehicle
      if (recording.shapes[s].group != "vehicle") {
        for (const Point& p : outlines.back()) {
          low = low.cwiseMin(p);
          high = high.cwiseMax(p);
        }
      }
    }
    panels.push_back(std::move(outlines));
    lows.push_back(low);
    highs.push_back(high);
  }
  // one scale for every panel: the largest rider's extent plus a margin
  double span_m = 2.0;
  for (std::size_t i = 0; i < panels.size(); ++i)
    span_m = std::max({span_m, highs[i].x() - lows[i].x() + 1.0, highs[i].y() - lows[i].y() + 1.0});
  constexpr double kPanel_px = 260.0;
  constexpr double kCaption_px = 22.0;
  const double scale = kPanel_px / span_m;
  const double width = kPanel_px * static_cast<double>(panels.size());
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n",
      width, kPanel_px + kCaption_px);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double left = kPanel_px * static_cast<double>(i);
    const Point centre = 0.5 * (lows[i] + highs[i]);
    const auto sx = [&](double x) { return left + 0.5 * kPanel_px + (x - centre.x()) * scale; };
    const auto sy = [&](double y) {
      return kCaption_px + 0.5 * kPanel_px - (y - centre.y()) * scale;
    };
    svg += fmt::format("<g clip-path=\"url(#panel{})\">\n", i);
    svg += fmt::format(
        "<clipPath id=\"panel{}\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
        "height=\"{:.1f}\"/></clipPath>\n",
        i, left, kCaption_px, kPanel_px, kPanel_px);
    if (view == KeyView::kSide)
      svg += fmt::format(
          "<line x1=\"{:.1f}\" x2=\"{:.1f}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#555\" "
          "stroke-width=\"2\"/>\n",
          left, left + kPanel_px, sy(0.0), sy(0.0));
    // the vehicle first, then the motorcycle, then the rider on top
    for (const char* group : {"vehicle", "ptw", "body", "helmet"}) {
      for (std::size_t s = 0; s < shapes; ++s) {
        if (recording.shapes[s].group != group) continue;
        std::string points;
        for (const Point& p : panels[i][s])
          points += fmt::format("{:.1f},{:.1f} ", sx(p.x()), sy(p.y()));
        svg += fmt::format(
            "<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"{}\" stroke=\"#333\" "
            "stroke-width=\"0.5\"><title>{}</title></polygon>\n",
            points, fill_of(group), std::string_view(group) == "vehicle" ? "0.5" : "0.9",
            markup_escaped(recording.shapes[s].name));
      }
    }
    svg += "</g>\n";
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
        "stroke=\"#999\"/>\n",
        left + 0.5, kCaption_px, kPanel_px - 1.0, kPanel_px);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"15\" text-anchor=\"middle\">{}</text>\n",
                       left + 0.5 * kPanel_px, markup_escaped(moments[i].label));
    // a 1 m scale bar in the corner
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#000\" "
        "stroke-width=\"2\"/><text x=\"{0:.1f}\" y=\"{3:.1f}\" font-size=\"10\">1 m</text>\n",
        left + 8.0, left + 8.0 + scale, kCaption_px + kPanel_px - 8.0,
        kCaption_px + kPanel_px - 12.0);
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace crashsweep::cli
