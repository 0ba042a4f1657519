#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace crashsweep::planar {

/// A rigid body of the planar model: mass, inertia about its centre of mass, and its initial
/// absolute coordinates (x, y of the centre of mass, angle counter-clockwise from x). SI.
struct PlanarBody {
  std::string name;
  double mass_kg = 0.0;
  double inertia_kgm2 = 0.0;
  Eigen::Vector3d initial_q = Eigen::Vector3d::Zero();
};

/// A joint between bodies i and j at points fixed in each (body frames, m), with a passive
/// spring-damper: torsional about the rest angle for a revolute joint (N m/rad, N m s/rad),
/// along the axis (body i's x axis) about the rest length for a prismatic one (N/m, N s/m).
struct PlanarJoint {
  enum class Type { kRevolute, kPrismatic };
  std::string name;
  Type type = Type::kRevolute;
  std::size_t i = 0;
  std::size_t j = 0;
  Eigen::Vector2d point_i_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d point_j_m = Eigen::Vector2d::Zero();
  double stiffness = 0.0;
  double damping = 0.0;
};

/// A tyre: a vertical spring-damper between a wheel's centre and the road (y = 0), pushing only;
/// longitudinal road forces act at the wheel centre with their moment on the carrier (swing arm,
/// fork), as a brake or a chain delivers it.
struct PlanarTyre {
  std::size_t wheel = 0;
  std::size_t carrier = 0;
  double radius_m = 0.0;
  double stiffness_n_per_m = 0.0;
  double damping_ns_per_m = 0.0;
};

/// The planar rider-and-motorcycle model of thesis chapter 5 / appendix A1.
struct RideModel {
  std::vector<PlanarBody> bodies;
  std::vector<PlanarJoint> joints;
  std::vector<PlanarTyre> tyres;
  double baumgarte_alpha = 10.0;  ///< eq. 5-126, 1/s
  double baumgarte_beta = 10.0;   ///< eq. 5-126 (used squared), 1/s

  /// Reads a file such as common/planar/data/ride_model.toml. Checks: positive masses and
  /// inertias, joints between known bodies that close (revolute points within 1 mm, prismatic
  /// point on the axis) in the initial coordinates, non-negative springs, tyres on known
  /// bodies. Throws datafile::DataFileError "FILE:LINE: context: key: reason" otherwise.
  static RideModel load(const std::filesystem::path& path);

  /// Index of a body by name; throws std::out_of_range if there is none.
  [[nodiscard]] std::size_t body_index(const std::string& name) const;
  [[nodiscard]] double total_mass_kg() const;
  /// The initial coordinates of every body, stacked (x, y, θ per body).
  [[nodiscard]] Eigen::VectorXd initial_coordinates() const;
  /// Sets every spring's damping (joints, tyres) to zero.
  void remove_damping();
};

/// The directory of the planar model's data: `planar/` inside the model data folder
/// (layout::model_data_dir).
/// @throws std::runtime_error if the model data folder does not exist.
std::filesystem::path ride_data_dir();

}  // namespace crashsweep::planar
