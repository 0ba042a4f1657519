#include <crashsweep/sim/com_sensor.hpp>
#include <crashsweep/sim/ode_world.hpp>

namespace crashsweep::sim {

Eigen::Matrix3d rotation_of(dBodyID body) {
  const dReal* r = dBodyGetRotation(body);
  Eigen::Matrix3d R_WB;
  R_WB << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return R_WB;
}

void to_ode_matrix(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    out[4 * i + 3] = 0.0;
    for (int j = 0; j < 3; ++j) out[4 * i + j] = R(i, j);
  }
}

void set_rotation(dBodyID body, const Eigen::Matrix3d& R_WB) {
  dMatrix3 rotation{};
  to_ode_matrix(R_WB, rotation);
  dBodySetRotation(body, rotation);
}

bool state_finite(dBodyID body) {
  return vector_of(dBodyGetPosition(body)).allFinite() &&
         vector_of(dBodyGetLinearVel(body)).allFinite() &&
         vector_of(dBodyGetAngularVel(body)).allFinite();
}

void ComSensor::before() {
  velocity_before_ = vector_of(dBodyGetLinearVel(body_));
  spin_before_ = vector_of(dBodyGetAngularVel(body_));
}

ComReading ComSensor::after(double step_s) const {
  const Eigen::Vector3d velocity = vector_of(dBodyGetLinearVel(body_));
  const Eigen::Vector3d spin = vector_of(dBodyGetAngularVel(body_));
  Eigen::Vector3d proper_W = (velocity - velocity_before_) / step_s;
  proper_W.z() += kGravity_mps2;
  const Eigen::Matrix3d R_BW = rotation_of(body_).transpose();
  ComReading reading;
  reading.acceleration_mps2 = R_BW * proper_W;
  reading.angular_velocity_radps = R_BW * spin;
  reading.angular_acceleration_radps2 = R_BW * ((spin - spin_before_) / step_s);
  return reading;
}

}  // namespace crashsweep::sim
