// Closed-form visibility on the analytic scenes (docs/scenes.md), for the tests of the reference
// and of the techniques that must match it.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aolab::test {

// A floor point at distance d from the `corner`'s infinite wall: the cosine-weighted directions
// that reach the wall within R are the disk's segment beyond a = d / R.
inline double corner_visibility(double d, double radius) {
  const double a = std::min(d / radius, 1.0);
  return 1 - (std::acos(a) - a * std::sqrt(1 - a * a)) / std::numbers::pi;
}

// A floor point at distance x from the contact point of `sphere_on_plane`'s unit sphere, with a
// radius reaching past the whole sphere: its form factor is (1 + x^2)^(-3/2).
inline double sphere_on_plane_visibility(double x) { return 1 - 1 / std::pow(x * x + 1, 1.5); }

}  // namespace aolab::test
