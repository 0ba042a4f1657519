#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <ode/ode.h>

#include <crashsweep/sim/contact_table.hpp>

namespace crashsweep::sim {

/// A collision shape taking part in penalty contact.
struct ContactShape {
  dGeomID geom = nullptr;
  dBodyID body = nullptr;  ///< null for static scenery (road, anvil)
  std::string contact_class;
  std::string name;  ///< what the contact log calls it, e.g. "head", "road"
  /// Penetration past which the contact cannot hold the body (the case diverges), m.
  double penetration_limit_m = 0.0;
};

/// One touch of two shapes: from the first step they overlap to the step they part.
struct ContactEvent {
  std::string a;
  std::string b;
  double start_s = 0.0;
  double end_s = -1.0;  ///< -1 while still touching
  double peak_force_n = 0.0;
};

/// The deepest penetration beyond its shape's limit, if any, after apply().
struct PenetrationExcess {
  bool exceeded = false;
  std::string a;
  std::string b;
  double depth_m = 0.0;
  double limit_m = 0.0;
};

/// Penalty contact between chosen pairs of shapes: ODE finds the overlaps and their depths, the
/// eq. 6-1 law of the pair's classes gives the force (with regularised friction), applied equal
/// and opposite at the contact point. Pairs are tested in the order they were added, so a case
/// is reproducible bit for bit. Keeps a log of every touch.
class PenaltyContacts {
 public:
  explicit PenaltyContacts(const ContactTable& laws) : laws_(laws) {}

  /// Registers a shape; returns its index.
  std::size_t add_shape(const ContactShape& shape);

  /// Tests shapes `a` and `b` (indices from add_shape) against each other every step. Throws
  /// std::out_of_range if the table has no law for their classes, std::invalid_argument for an
  /// index out of range or two static shapes.
  void add_pair(std::size_t a, std::size_t b);

  /// Finds the contacts at time `time_s` (s) and adds their forces to the bodies. Call once per
  /// step of `step_s` seconds, before stepping the world. Friction is capped at what stops the
  /// slip over a few steps, so a sticking contact does not chatter at any friction velocity.
  void apply(double time_s, double step_s);

  [[nodiscard]] const std::vector<ContactEvent>& log() const { return log_; }
  [[nodiscard]] const PenetrationExcess& excess() const { return excess_; }
  [[nodiscard]] double max_penetration_m() const { return max_penetration_m_; }
  [[nodiscard]] const std::vector<ContactShape>& shapes() const { return shapes_; }
  /// Sum of the normal forces on shape `index` in the last apply(), N.
  [[nodiscard]] double normal_force_on_n(std::size_t index) const;

 private:
  struct Pair {
    std::size_t a = 0;
    std::size_t b = 0;
    const ContactLaw* law = nullptr;
    double stopping_mass_kg = 0.0;
    std::ptrdiff_t open_event = -1;  ///< index into log_ while touching
  };

  const ContactTable& laws_;
  std::vector<ContactShape> shapes_;
  std::vector<Pair> pairs_;
  std::vector<ContactEvent> log_;
  std::vector<double> normal_force_n_;
  PenetrationExcess excess_;
  double max_penetration_m_ = 0.0;
};

}  // namespace crashsweep::sim
