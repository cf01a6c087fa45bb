#pragma once
//! \file NodeEquation.h
//! The implicit node equation of the characteristics model for a resistance other than the standard law:
//! g(v) = impedance v + R(u(v), v) - drive = 0 with g non-decreasing in v (every law of the catalogue), so
//! the root is bracketed from a guess and refined by regula falsi (Illinois).

#include <cmath>

namespace dm {

//! \p g as above; \p impedance (> 0) is the least slope of g, \p guess a start (the last step's v).
template <typename G>
double solveNodeEquation(const G& g, double impedance, double guess) {
  constexpr int kMaxIterations = 60;
  double a = guess;
  double ga = g(a);
  if (ga == 0.0) return a;
  // The slope is at least the impedance: this step lands or overshoots; widen until the sign changes.
  double step = -ga / impedance;
  double b = a + step;
  double gb = g(b);
  for (int k = 0; k < 60 && (ga > 0.0) == (gb > 0.0); ++k) {
    a = b;
    ga = gb;
    step *= 2.0;
    b = a + step;
    gb = g(b);
  }
  if ((ga > 0.0) == (gb > 0.0)) return b;  // no sign change (a non-monotone law): best effort
  int side = 0;
  for (int k = 0; k < kMaxIterations; ++k) {
    const double c = (a * gb - b * ga) / (gb - ga);
    const double gc = g(c);
    if (std::fabs(b - a) <= 1e-12 * (std::fabs(c) + 1e-6) || gc == 0.0) return c;
    if ((gc > 0.0) == (gb > 0.0)) {
      b = c;
      gb = gc;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = c;
      ga = gc;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace dm
