#pragma once
//! \file PrecompressionRamp.h
//! Shapes of the generator's precompression ramp: how S_p builds up before impact (App. B).

#include <string>

namespace dm {

//! How the precompression force rises over its ramp, s = 0 (ramp start) .. 1 (impact). Each shape goes
//! from 0 to 1; they differ in how the ramp ends at impact, which is what impact and S_p detection see.
//! The non-cycloidal shapes run on a clock phi(s) whose rate starts at zero and rises along a raised
//! cosine over the first half of the ramp to 4/3 (so that the start leaves the pile at rest at impact);
//! below, x = phi(s), which is linear in s over the second half.
enum class RampShape {
  Cycloidal,    //!< s - sin(2 pi s) / (2 pi): rate zero at both ends, flat at impact (the default)
  Linear,       //!< x: constant rate up to impact
  Exponential,  //!< (1 - exp(-x / 0.3)) / (1 - exp(-1 / 0.3)): a slow approach, still creeping at impact
  //! Adiabatic air compression (gamma 1.4) to a quarter of the volume, as in a Diesel hammer's cylinder
  //! before the ram strikes: ((1 - 0.75 x)^-1.4 - 1) / (4^1.4 - 1), rate largest at impact.
  Compression
};

//! The ramp's fraction of S_p at s (clamped to [0, 1] outside the ramp).
double rampFraction(RampShape shape, double s);

//! The fewest periods of the lowest mode of helmet, pile and elastic soil the ramp may last. 6 for all
//! shapes (a cycloidal ramp of n periods leaves at most 1 / (pi n (n^2 - 1)) of the static response as free
//! vibration; the start of the others is damped out by the soil), and for a shape whose rate still grows at
//! impact as many as keep the quasi-static lag S_p f''(1) / (2 pi n)^2 of the pile at impact within 0.2 %.
double minimumRampPeriods(RampShape shape);

//! "cycloidal" | "linear" | "exponential" | "compression"; throws std::invalid_argument otherwise.
RampShape parseRampShape(const std::string& text);
std::string toString(RampShape shape);

}  // namespace dm
