#include "synth/PrecompressionRamp.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace dm {

namespace {
constexpr double kExpTau = 0.3;       // time constant of the exponential approach, in ramp lengths
constexpr double kGamma = 1.4;        // adiabatic exponent of air
constexpr double kVolumeLoss = 0.75;  // the air is compressed to a quarter of its volume over the ramp
constexpr double kSoftStart = 0.5;    // the soft clock's raised-cosine start, in ramp lengths
constexpr double kClockRate = 1.0 / (1.0 - 0.5 * kSoftStart);  // its rate after the start

//! The clock of the non-cycloidal shapes: phi(0) = 0, phi(1) = 1, its rate rises from 0 along a raised
//! cosine over the first half of the ramp and stays kClockRate over the second. A ramp whose rate jumped
//! at its start would leave the pile ringing at impact (the cycloidal one starts smoothly by itself); the
//! end, which is what impact and S_p detection see, keeps the shape's own form.
double softClock(double s) {
  if (s < kSoftStart)
    return kClockRate * (0.5 * s - kSoftStart / (2.0 * std::numbers::pi) * std::sin(std::numbers::pi * s / kSoftStart));
  return kClockRate * (s - 0.5 * kSoftStart);
}
}  // namespace

double rampFraction(RampShape shape, double s) {
  if (s <= 0.0) return 0.0;
  if (s >= 1.0) return 1.0;
  switch (shape) {
    case RampShape::Cycloidal:
      return s - std::sin(2.0 * std::numbers::pi * s) / (2.0 * std::numbers::pi);  // rate rises and falls smoothly
    case RampShape::Linear:
      return softClock(s);
    case RampShape::Exponential:
      return (1.0 - std::exp(-softClock(s) / kExpTau)) / (1.0 - std::exp(-1.0 / kExpTau));
    case RampShape::Compression:
      return (std::pow(1.0 - kVolumeLoss * softClock(s), -kGamma) - 1.0) / (std::pow(1.0 - kVolumeLoss, -kGamma) - 1.0);
  }
  return s;
}

double minimumRampPeriods(RampShape shape) {
  if (shape != RampShape::Compression) return 6.0;
  // f''(1) of the compression ramp (the soft clock runs at kClockRate there); an elastic system follows a
  // smooth load P as (P - P'' / omega^2) / k.
  const double norm = std::pow(1.0 - kVolumeLoss, -kGamma) - 1.0;
  const double curvature = kClockRate * kClockRate * kGamma * (kGamma + 1.0) * kVolumeLoss * kVolumeLoss *
                           std::pow(1.0 - kVolumeLoss, -kGamma - 2.0) / norm;
  return std::max(6.0, std::sqrt(curvature / 0.002) / (2.0 * std::numbers::pi));
}

RampShape parseRampShape(const std::string& text) {
  for (RampShape r : {RampShape::Cycloidal, RampShape::Linear, RampShape::Exponential, RampShape::Compression})
    if (text == toString(r)) return r;
  throw std::invalid_argument("precompression ramp shape '" + text +
                              "' is not one of cycloidal, linear, exponential, compression");
}

std::string toString(RampShape shape) {
  switch (shape) {
    case RampShape::Cycloidal:
      return "cycloidal";
    case RampShape::Linear:
      return "linear";
    case RampShape::Exponential:
      return "exponential";
    case RampShape::Compression:
      return "compression";
  }
  return "cycloidal";
}

}  // namespace dm
