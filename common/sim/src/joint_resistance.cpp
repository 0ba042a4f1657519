#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include <crashsweep/sim/joint_resistance.hpp>

namespace crashsweep::sim {
namespace {

// the stop damping comes in over this much travel past the limit
constexpr double kStopDampingRamp_rad = 2.0 * std::numbers::pi / 180.0;

}  // namespace

Eigen::Vector3d swing_twist_angles(const Eigen::Matrix3d& R_PC) {
  // swing: the rotation about an axis in the x-y plane taking z onto the child's z axis
  const Eigen::Vector3d d = R_PC.col(2);
  const double sin_swing = std::hypot(d.x(), d.y());
  const double swing = std::atan2(sin_swing, d.z());
  // θ/sinθ → 1 as the swing vanishes
  const double scale = sin_swing > 1e-12 ? swing / sin_swing : 1.0;
  const Eigen::Vector3d swing_vector(-d.y() * scale, d.x() * scale, 0.0);
  const double swing_angle = swing_vector.norm();
  Eigen::Matrix3d R_swing = Eigen::Matrix3d::Identity();
  if (swing_angle > 0.0) {
    R_swing = Eigen::AngleAxisd(swing_angle, swing_vector / swing_angle).toRotationMatrix();
  }
  // twist: what is left, a rotation about z
  const Eigen::Matrix3d R_twist = R_swing.transpose() * R_PC;
  const double twist = std::atan2(R_twist(1, 0), R_twist(0, 0));
  return {swing_vector.x(), swing_vector.y(), twist};
}

Eigen::Matrix3d rotation_from_swing_twist(const Eigen::Vector3d& angles_rad) {
  const Eigen::Vector3d swing_vector(angles_rad.x(), angles_rad.y(), 0.0);
  const double swing_angle = swing_vector.norm();
  Eigen::Matrix3d R_swing = Eigen::Matrix3d::Identity();
  if (swing_angle > 0.0) {
    R_swing = Eigen::AngleAxisd(swing_angle, swing_vector / swing_angle).toRotationMatrix();
  }
  return R_swing * Eigen::AngleAxisd(angles_rad.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

double passive_axis_moment_nm(const Joint& joint, std::size_t axis, double angle_rad,
                              double rate_radps, double neutral_rad) {
  const AxisRange& range = joint.range[axis];
  // relaxed muscle tone holding the initial posture, and the joint's own viscosity
  double moment =
      -joint.soft_nm_per_rad * (angle_rad - neutral_rad) - joint.damping_nms_per_rad * rate_radps;
  // ligaments and bone beyond the range of motion
  double excess = 0.0;
  if (angle_rad > range.max_rad) excess = angle_rad - range.max_rad;
  if (angle_rad < range.min_rad) excess = angle_rad - range.min_rad;
  if (excess != 0.0) {
    const double ramp = std::min(1.0, std::abs(excess) / kStopDampingRamp_rad);
    moment -= joint.stop_nm_per_rad * excess + joint.stop_damping_nms_per_rad * ramp * rate_radps;
  }
  return moment;
}

}  // namespace crashsweep::sim
