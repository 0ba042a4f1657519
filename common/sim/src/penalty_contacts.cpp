#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <crashsweep/sim/contact_law.hpp>
#include <crashsweep/sim/penalty_contacts.hpp>

namespace crashsweep::sim {
namespace {

// a box on a plane touches at up to four corners
constexpr int kMaxContactsPerPair = 4;
// explicit friction stops at most this fraction of the slip per step (the mass at a contact
// point of a spinning body is below the body's mass)
constexpr double kFrictionStopFraction = 0.25;

double mass_of(dBodyID body) {
  if (body == nullptr) return 0.0;
  dMass mass;
  dBodyGetMass(body, &mass);
  return mass.mass;
}

double dot(const dReal* a, const dReal* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void point_velocity(dBodyID body, const dReal* point, dVector3 velocity) {
  if (body == nullptr) {
    velocity[0] = velocity[1] = velocity[2] = 0.0;
    return;
  }
  dBodyGetPointVel(body, point[0], point[1], point[2], velocity);
}

}  // namespace

std::size_t PenaltyContacts::add_shape(const ContactShape& shape) {
  shapes_.push_back(shape);
  normal_force_n_.push_back(0.0);
  return shapes_.size() - 1;
}

void PenaltyContacts::add_pair(std::size_t a, std::size_t b) {
  if (a >= shapes_.size() || b >= shapes_.size() || a == b)
    throw std::invalid_argument("contact pair needs two different registered shapes");
  if (shapes_[a].body == nullptr && shapes_[b].body == nullptr)
    throw std::invalid_argument(fmt::format("contact pair {}/{}: both shapes are static",
                                            shapes_[a].name, shapes_[b].name));
  Pair pair;
  pair.a = a;
  pair.b = b;
  pair.law = &laws_.law(shapes_[a].contact_class, shapes_[b].contact_class);
  // the reduced mass of the two bodies (a static one is infinitely heavy)
  const double mass_a = mass_of(shapes_[a].body);
  const double mass_b = mass_of(shapes_[b].body);
  pair.stopping_mass_kg = mass_a == 0.0   ? mass_b
                          : mass_b == 0.0 ? mass_a
                                          : mass_a * mass_b / (mass_a + mass_b);
  pairs_.push_back(pair);
}

double PenaltyContacts::normal_force_on_n(std::size_t index) const {
  return normal_force_n_.at(index);
}

void PenaltyContacts::apply(double time_s, double step_s) {
  std::fill(normal_force_n_.begin(), normal_force_n_.end(), 0.0);
  excess_ = PenetrationExcess{};
  std::array<dContactGeom, kMaxContactsPerPair> contacts{};
  for (Pair& pair : pairs_) {
    const ContactShape& a = shapes_[pair.a];
    const ContactShape& b = shapes_[pair.b];
    const int found =
        dCollide(a.geom, b.geom, kMaxContactsPerPair, contacts.data(), sizeof(dContactGeom));
    double pair_force_n = 0.0;
    for (int i = 0; i < found; ++i) {
      const dContactGeom& contact = contacts[static_cast<std::size_t>(i)];
      if (!(contact.depth > 0.0)) continue;
      // the normal points into a: moving a along it separates the two
      dVector3 velocity_a;
      dVector3 velocity_b;
      point_velocity(a.body, contact.pos, velocity_a);
      point_velocity(b.body, contact.pos, velocity_b);
      const std::array<double, 3> relative{velocity_a[0] - velocity_b[0],
                                           velocity_a[1] - velocity_b[1],
                                           velocity_a[2] - velocity_b[2]};
      const double closing = -dot(relative.data(), contact.normal);
      const double normal_force = normal_force_n(*pair.law, contact.depth, closing);
      std::array<double, 3> slip{};
      for (std::size_t k = 0; k < 3; ++k) slip[k] = relative[k] + closing * contact.normal[k];
      const double slip_speed = std::sqrt(dot(slip.data(), slip.data()));
      // friction per unit slip speed: the law, capped at the force that would stop a quarter of
      // the slip of the lighter body within this step (explicit friction must not overshoot)
      double friction = 0.0;
      if (slip_speed > 0.0) {
        const double stopping_n =
            kFrictionStopFraction * pair.stopping_mass_kg * slip_speed / step_s;
        friction = std::min(friction_force_n(*pair.law, normal_force, slip_speed), stopping_n) /
                   slip_speed;
      }
      std::array<double, 3> force{};
      for (std::size_t k = 0; k < 3; ++k)
        force[k] = normal_force * contact.normal[k] - friction * slip[k];
      if (a.body != nullptr)
        dBodyAddForceAtPos(a.body, force[0], force[1], force[2], contact.pos[0], contact.pos[1],
                           contact.pos[2]);
      if (b.body != nullptr)
        dBodyAddForceAtPos(b.body, -force[0], -force[1], -force[2], contact.pos[0], contact.pos[1],
                           contact.pos[2]);
      pair_force_n += normal_force;
      max_penetration_m_ = std::max(max_penetration_m_, contact.depth);
      const double limit = std::min(a.body != nullptr ? a.penetration_limit_m : 1e9,
                                    b.body != nullptr ? b.penetration_limit_m : 1e9);
      if (contact.depth > limit && contact.depth - limit > excess_.depth_m - excess_.limit_m) {
        excess_ = PenetrationExcess{true, a.name, b.name, contact.depth, limit};
      }
    }
    normal_force_n_[pair.a] += pair_force_n;
    normal_force_n_[pair.b] += pair_force_n;

    // the log: a touch opens on the first overlapping step and closes when the shapes part
    const bool touching = pair_force_n > 0.0 || found > 0;
    if (touching && pair.open_event < 0) {
      pair.open_event = static_cast<std::ptrdiff_t>(log_.size());
      log_.push_back(ContactEvent{a.name, b.name, time_s, -1.0, 0.0});
    }
    if (pair.open_event >= 0) {
      ContactEvent& event = log_[static_cast<std::size_t>(pair.open_event)];
      event.peak_force_n = std::max(event.peak_force_n, pair_force_n);
      if (!touching) {
        event.end_s = time_s;
        pair.open_event = -1;
      }
    }
  }
}

}  // namespace crashsweep::sim
