#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace crashsweep::sim {

/// One collision shape as a replay draws it.
struct RecordedShape {
  enum class Kind { kBox, kCapsule, kSphere };
  std::string name;   ///< as the contact log calls it ("head", "vehicle:bonnet", "ptw:tank")
  std::string group;  ///< "body", "helmet", "ptw" or "vehicle"
  Kind kind = Kind::kBox;
  /// Box: edge lengths along its x, y, z (m). Capsule: radius, length of the cylinder between
  /// the caps along its z, 0 (m). Sphere: radius, 0, 0 (m).
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};

/// The poses of a scene's shapes at regular moments: what a 3-D replay of a case shows. The road
/// is the plane z = 0 and is not recorded.
struct PoseRecording {
  /// Time between frames, s (250 frames per simulated second by default). A frame is taken at
  /// the first step that reaches each multiple of it, and one at the end.
  double interval_s = 0.004;
  std::vector<RecordedShape> shapes;
  std::vector<double> times_s;  ///< one per frame, rising
  /// Frame after frame, shape after shape: position (m, world) then the unit quaternion
  /// w, x, y, z of the shape's frame in the world; 7 values per shape per frame.
  std::vector<double> poses;

  [[nodiscard]] std::size_t frame_count() const { return times_s.size(); }
};

}  // namespace crashsweep::sim
