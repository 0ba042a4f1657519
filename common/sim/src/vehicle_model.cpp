#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <crashsweep/sim/contact_table.hpp>
#include <crashsweep/sim/vehicle_model.hpp>

#include "part_reader.hpp"

namespace crashsweep::sim {
namespace {

// the corners of a part's box (a sphere's bounding box), in the vehicle frame
std::vector<Eigen::Vector3d> corners(const RigidPart& part) {
  const Eigen::Vector3d half = part.kind == RigidPart::Kind::kSphere
                                   ? Eigen::Vector3d(Eigen::Vector3d::Constant(part.radius_m))
                                   : Eigen::Vector3d(0.5 * part.size_m);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) != 0 ? 1.0 : -1.0, (i & 2) != 0 ? 1.0 : -1.0,
                               (i & 4) != 0 ? 1.0 : -1.0);
    points.push_back(part.centre_m + part.R_BP * sign.cwiseProduct(half));
  }
  return points;
}

}  // namespace

VehicleModel VehicleModel::load(const std::filesystem::path& path) {
  const datafile::TomlFields fields(path);
  const toml::table document = fields.parse();
  fields.only(document, {"name", "description", "part"}, "");
  VehicleModel vehicle;
  vehicle.name = fields.text(document, "name", "");
  vehicle.description = fields.text(document, "description", "");
  vehicle.parts = detail::read_parts(fields, document, "part", "vehicle " + vehicle.name);
  return vehicle;
}

double VehicleModel::front_x_m(double z_low_m, double z_high_m) const {
  double banded = -std::numeric_limits<double>::infinity();
  double overall = -std::numeric_limits<double>::infinity();
  for (const RigidPart& part : parts) {
    const auto points = corners(part);
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    double front = -std::numeric_limits<double>::infinity();
    for (const auto& point : points) {
      low = std::min(low, point.z());
      high = std::max(high, point.z());
      front = std::max(front, point.x());
    }
    overall = std::max(overall, front);
    if (high >= z_low_m && low <= z_high_m) banded = std::max(banded, front);
  }
  return std::isfinite(banded) ? banded : overall;
}

std::vector<std::string> available_vehicles() {
  std::vector<std::string> names;
  const auto dir = model_data_dir() / "vehicles";
  if (std::filesystem::is_directory(dir)) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

VehicleModel load_vehicle(const std::string& name) {
  const auto names = available_vehicles();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw std::invalid_argument(
        fmt::format("unknown vehicle '{}' (available: {})", name, fmt::join(names, ", ")));
  }
  return VehicleModel::load(model_data_dir() / "vehicles" / (name + ".toml"));
}

}  // namespace crashsweep::sim
