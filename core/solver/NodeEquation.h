#pragma once
//! \file NodeEquation.h
//! The implicit node equation of the characteristics model for a resistance other than the standard law:
//! g(v) = impedance v + R(u(v), v) - drive = 0 with g non-decreasing in v (every law of the catalogue), so
//! the root is bracketed from a guess and refined by regula falsi (Illinois).

#include <cmath>

namespace dm {

//! How solveNodeEquation decides that it has converged.
enum class NodeStop {
  //! The bracket is narrower than 1e-12 (|v| + 1e-6), or g is exactly 0.
  Bracket,
  //! As Bracket, or |g| <= 1e-12 impedance (|v| + 1e-6): since the slope of g is at least the impedance, the
  //! root is then as close as the bracket test guarantees. Regula falsi lands on the root of a linear piece
  //! in one step, where the bracket test would go on narrowing (5-10 more evaluations of the law).
  Residual
};

//! \p g as above; \p impedance (> 0) is the least slope of g, \p guess a start (the last step's v).
template <typename G>
double solveNodeEquation(const G& g, double impedance, double guess, NodeStop stop = NodeStop::Bracket) {
  constexpr int kMaxIterations = 60;
  const bool residualStop = stop == NodeStop::Residual;
  const auto small = [&](double x, double gx) {
    return gx == 0.0 || (residualStop && std::fabs(gx) <= 1e-12 * impedance * (std::fabs(x) + 1e-6));
  };
  double a = guess;
  double ga = g(a);
  if (small(a, ga)) return a;
  // The slope is at least the impedance: this step lands or overshoots; widen until the sign changes.
  double step = -ga / impedance;
  double b = a + step;
  double gb = g(b);
  if (residualStop && small(b, gb)) return b;
  for (int k = 0; k < 60 && (ga > 0.0) == (gb > 0.0); ++k) {
    a = b;
    ga = gb;
    step *= 2.0;
    b = a + step;
    gb = g(b);
    if (residualStop && small(b, gb)) return b;
  }
  if ((ga > 0.0) == (gb > 0.0)) return b;  // no sign change (a non-monotone law): best effort
  int side = 0;
  for (int k = 0; k < kMaxIterations; ++k) {
    const double c = (a * gb - b * ga) / (gb - ga);
    const double gc = g(c);
    if (std::fabs(b - a) <= 1e-12 * (std::fabs(c) + 1e-6) || small(c, gc)) return c;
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
