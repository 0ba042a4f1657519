#pragma once

namespace crashsweep::sim {

/// The normal contact law of thesis section 6.4, eq. 6-1, with regularised Coulomb friction:
///   F_n = K x^e + B S(x / d) dx/dt,   S(u) = u² (3 - 2u) on 0 < u < 1, 0 below, 1 above,
/// with x the penetration in m and dx/dt its rate in m/s (positive while closing). F_n never
/// pulls (it is clamped at zero), so a separating contact with damping does not stick.
struct ContactLaw {
  double stiffness = 0.0;               ///< K, in N / m^e
  double exponent = 1.0;                ///< e, dimensionless (1 linear, 1.5 Hertz)
  double damping_nspm = 0.0;            ///< B, in N s / m
  double damping_depth_m = 1e-3;        ///< d, penetration at which damping reaches B, in m
  double friction_coefficient = 0.0;    ///< μ, Coulomb
  double friction_velocity_mps = 0.01;  ///< slip speed at which friction reaches μ F_n, in m/s
};

/// The cubic ramp S(u) of eq. 6-1.
double damping_ramp(double u);

/// Normal force in N for penetration `penetration_m` and its rate `penetration_rate_mps`.
/// Zero for no penetration. Throws std::invalid_argument if the law is not usable (negative
/// stiffness or damping, non-positive exponent or depth).
double normal_force_n(const ContactLaw& law, double penetration_m, double penetration_rate_mps);

/// Magnitude of the friction force in N for a normal force and a slip speed in m/s:
/// μ F_n min(1, |v| / v_friction) (regularised, so a resting contact has no chatter).
double friction_force_n(const ContactLaw& law, double normal_force_n, double slip_speed_mps);

/// Throws std::invalid_argument naming `what` unless every parameter is finite and in range.
void require_valid(const ContactLaw& law, const char* what);

}  // namespace crashsweep::sim
