#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/sim/head_drop.hpp>
#include <crashsweep/sim/ode_world.hpp>

namespace crashsweep::sim {
namespace {

// the head starts this far above the anvil, with its speed set to meet it at the impact speed
constexpr double kInitialGap_m = 5e-4;
// a penetration past this fraction of the contact radius means the law cannot hold the body
constexpr double kDivergedPenetrationFraction = 0.5;

using Vector = std::array<double, 3>;

Vector to_vector(const dReal* v) { return {v[0], v[1], v[2]}; }

// b = R^T w: a world vector in body axes (ODE's dMatrix3 is row-major, 4 to a row)
Vector to_body(const dReal* rotation, const Vector& world) {
  Vector body{};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i)
      body[static_cast<std::size_t>(j)] += rotation[4 * i + j] * world[static_cast<std::size_t>(i)];
  }
  return body;
}

double dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

bool finite(const Vector& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// a rotation that turns the impacting side of the head to face -z (the anvil)
void orientation_for(ImpactSide side, dMatrix3 rotation) {
  constexpr double kQuarter = std::numbers::pi / 2.0;
  switch (side) {
    case ImpactSide::kFrontal:
      dRFromAxisAndAngle(rotation, 0, 1, 0, kQuarter);
      return;  // +x down
    case ImpactSide::kLateral:
      dRFromAxisAndAngle(rotation, 1, 0, 0, -kQuarter);
      return;  // +y (left) down
    case ImpactSide::kOccipital:
      dRFromAxisAndAngle(rotation, 0, 1, 0, -kQuarter);
      return;  // -x down
    case ImpactSide::kCrown:
      dRFromAxisAndAngle(rotation, 1, 0, 0, std::numbers::pi);
      return;  // +z down
  }
}

}  // namespace

ImpactSide parse_impact_side(const std::string& text) {
  if (text == "frontal") return ImpactSide::kFrontal;
  if (text == "lateral") return ImpactSide::kLateral;
  if (text == "occipital") return ImpactSide::kOccipital;
  if (text == "crown") return ImpactSide::kCrown;
  throw std::invalid_argument(fmt::format(
      "unknown orientation '{}' (expected frontal, lateral, occipital or crown)", text));
}

void require_valid(const HeadDropCase& drop) {
  if (!(drop.impact_speed_mps > 0.0 && drop.impact_speed_mps <= 15.0)) {
    throw std::invalid_argument(
        fmt::format("impact speed {} m/s is outside (0, 15] m/s", drop.impact_speed_mps));
  }
  if (!(drop.step_s >= 1e-6 && drop.step_s <= 1e-4)) {
    throw std::invalid_argument(
        fmt::format("step {} s is outside [1e-06, 0.0001] s (the head sensors need at least 10 kHz "
                    "for CFC 1000)",
                    drop.step_s));
  }
  if (!(drop.duration_s >= 0.005 && drop.duration_s <= 1.0)) {
    throw std::invalid_argument(
        fmt::format("duration {} s is outside [0.005, 1] s", drop.duration_s));
  }
}

const criteria::Channel& HeadDropResult::channel(const std::string& name) const {
  const auto found = std::find(channel_names.begin(), channel_names.end(), name);
  if (found == channel_names.end()) throw std::out_of_range("no channel " + name);
  return channels[static_cast<std::size_t>(found - channel_names.begin())];
}

HeadDropResult run_head_drop(const HeadDropCase& drop, const ContactTable& contacts,
                             const HeadModel& model) {
  require_valid(drop);
  const std::string contact_class = drop.helmet ? "helmet" : "head";
  const ContactLaw& law = contacts.law(contact_class, "rigid");
  const double radius = drop.helmet ? model.helmet_radius_m : model.head_radius_m;

  OdeWorld ode;

  // the head (and helmet, rigidly attached and concentric) as one body
  dBodyID head = dBodyCreate(ode.world());
  dMass mass;
  dMassSetParameters(&mass, model.head_mass_kg, 0, 0, 0, model.head_inertia_kgm2[0],
                     model.head_inertia_kgm2[1], model.head_inertia_kgm2[2], 0, 0, 0);
  if (drop.helmet) {
    // a thin spherical shell: I = 2/3 m r²
    const double shell =
        2.0 / 3.0 * model.helmet_mass_kg * model.helmet_radius_m * model.helmet_radius_m;
    dMass helmet_mass;
    dMassSetParameters(&helmet_mass, model.helmet_mass_kg, 0, 0, 0, shell, shell, shell, 0, 0, 0);
    dMassAdd(&mass, &helmet_mass);
  }
  dBodySetMass(head, &mass);
  dGeomID shape = dCreateSphere(ode.space(), radius);
  dGeomSetBody(shape, head);
  dGeomID anvil = dCreatePlane(ode.space(), 0, 0, 1, 0);

  dMatrix3 rotation;
  orientation_for(drop.side, rotation);
  dBodySetRotation(head, rotation);
  dBodySetPosition(head, 0, 0, radius + kInitialGap_m);
  const double start_speed = std::sqrt(std::max(
      0.0, drop.impact_speed_mps * drop.impact_speed_mps - 2.0 * kGravity_mps2 * kInitialGap_m));
  dBodySetLinearVel(head, 0, 0, -start_speed);

  const auto steps = static_cast<std::size_t>(std::ceil(drop.duration_s / drop.step_s - 1e-9));
  HeadDropResult result;
  result.impact_speed_mps = drop.impact_speed_mps;
  result.channel_names = {"ax", "ay", "az", "wx", "wy", "wz", "alphax", "alphay", "alphaz"};
  result.channels.assign(
      result.channel_names.size(),
      criteria::Channel{drop.step_s, 1.0 / drop.step_s, std::vector<double>(steps, 0.0)});

  bool touched = false;
  bool released = false;
  double first_contact_s = 0.0;
  double last_contact_s = 0.0;
  std::size_t done = 0;
  for (std::size_t n = 0; n < steps; ++n) {
    const double time_s = static_cast<double>(n) * drop.step_s;
    const Vector velocity_before = to_vector(dBodyGetLinearVel(head));
    const Vector spin_before = to_vector(dBodyGetAngularVel(head));

    // penalty contact from the collision depth (eq. 6-1) with regularised friction
    dContactGeom contact;
    if (dCollide(shape, anvil, 1, &contact, sizeof(dContactGeom)) > 0 && contact.depth > 0.0) {
      const Vector normal = to_vector(contact.normal);  // points into the head
      dVector3 point_velocity;
      dBodyGetPointVel(head, contact.pos[0], contact.pos[1], contact.pos[2], point_velocity);
      const Vector slip_velocity = to_vector(point_velocity);
      const double closing = -dot(slip_velocity, normal);
      const double normal_force = normal_force_n(law, contact.depth, closing);
      Vector tangential{};
      for (std::size_t i = 0; i < 3; ++i) tangential[i] = slip_velocity[i] + closing * normal[i];
      const double slip = std::sqrt(dot(tangential, tangential));
      const double friction = slip > 0.0 ? friction_force_n(law, normal_force, slip) / slip : 0.0;
      dBodyAddForceAtPos(head, normal_force * normal[0] - friction * tangential[0],
                         normal_force * normal[1] - friction * tangential[1],
                         normal_force * normal[2] - friction * tangential[2], contact.pos[0],
                         contact.pos[1], contact.pos[2]);
      result.max_penetration_m = std::max(result.max_penetration_m, contact.depth);
      if (!touched) first_contact_s = time_s;
      touched = true;
      last_contact_s = time_s + drop.step_s;
      if (contact.depth > kDivergedPenetrationFraction * radius) {
        result.status = "diverged";
        result.message = fmt::format(
            "{} penetrates the anvil by {:.4f} m at t = {:.5f} s (limit {:.4f} m)", contact_class,
            contact.depth, time_s, kDivergedPenetrationFraction * radius);
        break;
      }
    } else if (touched && !released) {
      released = true;
      result.rebound_speed_mps = std::max(0.0, dBodyGetLinearVel(head)[2]);
    }

    ode.step(drop.step_s);

    const Vector velocity_after = to_vector(dBodyGetLinearVel(head));
    const Vector spin_after = to_vector(dBodyGetAngularVel(head));
    if (!finite(velocity_after) || !finite(spin_after) ||
        !finite(to_vector(dBodyGetPosition(head)))) {
      result.status = "diverged";
      result.message = fmt::format("{} state is not finite at t = {:.5f} s", contact_class,
                                   time_s + drop.step_s);
      break;
    }

    // what an accelerometer at the centre of mass reads: kinematic acceleration less gravity,
    // in head axes; angular rate and acceleration in head axes too
    const dReal* rotation_now = dBodyGetRotation(head);
    Vector proper{};
    Vector angular_acceleration{};
    for (std::size_t i = 0; i < 3; ++i) {
      proper[i] = (velocity_after[i] - velocity_before[i]) / drop.step_s;
      angular_acceleration[i] = (spin_after[i] - spin_before[i]) / drop.step_s;
    }
    proper[2] += kGravity_mps2;
    const Vector proper_head = to_body(rotation_now, proper);
    const Vector spin_head = to_body(rotation_now, spin_after);
    const Vector angular_head = to_body(rotation_now, angular_acceleration);
    for (std::size_t i = 0; i < 3; ++i) {
      result.channels[i].values[n] = proper_head[i];
      result.channels[3 + i].values[n] = spin_head[i];
      result.channels[6 + i].values[n] = angular_head[i];
    }
    done = n + 1;
  }

  for (auto& channel : result.channels) channel.values.resize(done);
  result.contact_duration_s = touched ? last_contact_s - first_contact_s : 0.0;
  result.simulated_s = static_cast<double>(done) * drop.step_s;
  return result;
}

}  // namespace crashsweep::sim
