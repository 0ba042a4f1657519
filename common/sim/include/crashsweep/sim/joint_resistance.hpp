#pragma once

#include <cstddef>

#include <Eigen/Core>

#include <crashsweep/sim/body_model.hpp>

namespace crashsweep::sim {

/// Angles of a ball joint from the rotation R_PC of the child in the parent's frame (both frames
/// parallel in the reference posture): the swing that carries the parent's z axis onto the
/// child's, as a rotation vector (x, y, 0), then the twist about the child's z axis (z).
/// Radians; defined everywhere but at a swing of 180°. A hinge about y has angles (0, θ, 0).
Eigen::Vector3d swing_twist_angles(const Eigen::Matrix3d& R_PC);

/// The rotation with the given swing-twist angles (the inverse of swing_twist_angles).
Eigen::Matrix3d rotation_from_swing_twist(const Eigen::Vector3d& angles_rad);

/// Passive moment about one joint axis, N m, for angle `angle_rad` and rate `rate_radps`:
/// a soft spring toward `neutral_rad` inside the range, a steep spring beyond it with its own
/// damping (ramped in over the first 2° past the limit so the moment stays continuous), and the
/// joint's viscous damping everywhere. `axis` is 0, 1, 2 for x, y, z.
double passive_axis_moment_nm(const Joint& joint, std::size_t axis, double angle_rad,
                              double rate_radps, double neutral_rad);

}  // namespace crashsweep::sim
