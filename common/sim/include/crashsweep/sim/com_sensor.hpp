#pragma once

#include <Eigen/Core>
#include <ode/ode.h>

namespace crashsweep::sim {

/// What a sensor block at a body's centre of mass reads over one step, in the body's axes:
/// the proper linear acceleration (kinematic acceleration less gravity, what an accelerometer
/// measures) in m/s², the angular velocity in rad/s and the angular acceleration in rad/s².
struct ComReading {
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_radps2 = Eigen::Vector3d::Zero();
};

/// Differentiates a body's velocities across a step: call before() ahead of the step and
/// after() once it is done.
class ComSensor {
 public:
  explicit ComSensor(dBodyID body) : body_(body) {}

  void before();
  /// The reading over the step of `step_s` seconds just taken (gravity −z, 9.80665 m/s²).
  [[nodiscard]] ComReading after(double step_s) const;

 private:
  dBodyID body_;
  Eigen::Vector3d velocity_before_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d spin_before_ = Eigen::Vector3d::Zero();
};

/// A body's rotation R_WB as an Eigen matrix (ODE stores it row-major, 4 to a row).
Eigen::Matrix3d rotation_of(dBodyID body);

/// An ODE vector as an Eigen one.
inline Eigen::Vector3d vector_of(const dReal* v) { return {v[0], v[1], v[2]}; }

/// A rotation as ODE stores it (row-major, 4 to a row).
void to_ode_matrix(const Eigen::Matrix3d& R, dMatrix3 out);

/// Sets a body's rotation R_WB.
void set_rotation(dBodyID body, const Eigen::Matrix3d& R_WB);

/// Whether a body's position and velocities are all finite.
bool state_finite(dBodyID body);

}  // namespace crashsweep::sim
