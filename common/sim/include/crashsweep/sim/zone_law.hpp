#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace crashsweep::sim {

/// How a zone of a vehicle's front (bumper, bonnet, windscreen, A-pillar, ...) gives under an
/// impactor: a loading curve of force against the zone's own deflection, as a pedestrian
/// impactor test measures it, then the hard structure behind it (the engine under a bonnet, the
/// beam behind a bumper's foam) once the deflection uses up the clearance, and unloading with a
/// permanent set (a dented panel does not spring back):
///   loading   F(x) = curve(x) + k_backing max(0, x - clearance),
///   unloading F(x) = F(x_max) (x - x_set) / (x_max - x_set) for x_set < x < x_max, 0 below,
///             x_set = permanent_set_fraction x_max,
/// with x_max the deepest deflection so far. Reloading climbs the unloading line back to the
/// loading curve. The curve is linear between its points and flat past its last one.
/// (Anderson, Long and Serre 2009, Nonlinear Dyn. 58: a crush contact with permanent
/// indentation; here its rate term is left out: the curves are dynamic ones, measured at the
/// test speeds.)
struct ZoneLaw {
  std::string contact_class;            ///< the vehicle parts' class, e.g. "bonnet"
  std::vector<double> deflection_m;     ///< from 0, strictly increasing
  std::vector<double> force_n;          ///< from 0, never decreasing
  double clearance_m = 0.0;             ///< deflection at which the backing starts
  double backing_nspm = 0.0;            ///< stiffness of the structure behind, N/m
  double permanent_set_fraction = 0.0;  ///< share of the deepest deflection that stays, [0, 1)
  double force_scale = 1.0;             ///< a case's stiffness factor on curve and backing
};

/// The zone's state in one contact.
struct ZoneState {
  double max_deflection_m = 0.0;
};

/// Throws std::invalid_argument naming the zone's class and the field unless the curve has at
/// least two points, starts at (0, 0), rises in deflection, never falls in force, and clearance,
/// backing and set are finite and in range.
void require_valid(const ZoneLaw& zone);

/// The loading curve at deflection `deflection_m` (m), N, backing included.
double zone_loading_force_n(const ZoneLaw& zone, double deflection_m);

/// The force (N) at deflection `deflection_m` (m) given `state`, without changing it. Throws
/// std::invalid_argument for a negative deflection.
double zone_force_at_n(const ZoneLaw& zone, double deflection_m, const ZoneState& state);

/// zone_force_at_n(), then the state takes the deflection if it is the deepest so far.
double zone_force_n(const ZoneLaw& zone, double deflection_m, ZoneState& state);

/// The deflection x in [0, approach] at which two contacts in series carry one force,
/// first(x) = second(approach - x), for forces that never fall with their own deflection:
/// Brent's method (inverse quadratic interpolation and secant steps inside a bracket that
/// always holds the root, bisection when they stall; Brent 1973, "Algorithms for Minimization
/// without Derivatives", ch. 4) to within 1e-12 m. 0 for no approach. A penalty contact solves
/// this every step for a helmet's liner against its wearer's head, and again for that stack
/// against a vehicle zone (one solve inside the other), so the function calls count: about ten
/// where a bisection to the same tolerance took forty.
template <typename First, typename Second>
double split_series_m(double approach_m, const First& first, const Second& second) {
  if (!(approach_m > 0.0)) return 0.0;
  constexpr double kTolerance_m = 1e-12;
  constexpr double kEpsilon = 2.220446049250313e-16;
  // g rises with x: below 0 the first gives less than the second, above 0 more
  const auto g = [&](double x) { return first(x) - second(approach_m - x); };
  double a = 0.0;
  double b = approach_m;
  double ga = g(a);
  double gb = g(b);
  if (!(ga < 0.0)) return a;  // the first is at least as stiff from the start
  if (!(gb > 0.0)) return b;  // the second never gives less than the first
  double c = a;
  double gc = ga;
  double step = b - a;
  double previous_step = step;
  for (int i = 0; i < 200; ++i) {
    // c is the far end of the bracket [b, c]; b the best estimate
    if ((gb > 0.0) == (gc > 0.0)) {
      c = a;
      gc = ga;
      step = b - a;
      previous_step = step;
    }
    if (std::abs(gc) < std::abs(gb)) {
      a = b;
      b = c;
      c = a;
      ga = gb;
      gb = gc;
      gc = ga;
    }
    const double tolerance = 2.0 * kEpsilon * std::abs(b) + 0.5 * kTolerance_m;
    const double half = 0.5 * (c - b);
    if (std::abs(half) <= tolerance || gb == 0.0) return b;
    if (std::abs(previous_step) >= tolerance && std::abs(ga) > std::abs(gb)) {
      // interpolate: the secant through a and b, or the inverse quadratic through a, b, c
      const double s = gb / ga;
      double p = 0.0;
      double q = 0.0;
      if (a == c) {
        p = 2.0 * half * s;
        q = 1.0 - s;
      } else {
        const double qa = ga / gc;
        const double r = gb / gc;
        p = s * (2.0 * half * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0)
        q = -q;
      else
        p = -p;
      // take it only inside the bracket and if it shrinks faster than bisection would
      if (2.0 * p <
          std::min(3.0 * half * q - std::abs(tolerance * q), std::abs(previous_step * q))) {
        previous_step = step;
        step = p / q;
      } else {
        step = half;
        previous_step = step;
      }
    } else {
      step = half;
      previous_step = step;
    }
    a = b;
    ga = gb;
    b += std::abs(step) > tolerance ? step : (half > 0.0 ? tolerance : -tolerance);
    gb = g(b);
  }
  return b;
}

}  // namespace crashsweep::sim
