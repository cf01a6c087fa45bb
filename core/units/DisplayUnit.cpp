#include "units/DisplayUnit.h"

#include <stdexcept>

namespace dm::units {

DisplayUnit DisplayUnit::of(Quantity quantity) {
  switch (quantity) {
    case Quantity::None:
      return {1.0, "", 1.0, ""};
    case Quantity::Length:
      return {1.0, "m", ft, "ft"};
    case Quantity::SmallLength:
      return {1e-3, "mm", inch, "in"};
    case Quantity::Velocity:
      return {1.0, "m/s", ft, "ft/s"};
    case Quantity::Force:
      return {kN, "kN", kip, "kip"};
    case Quantity::Area:
      return {1.0, "m^2", in2, "in^2"};
    case Quantity::Stiffness:
      return {kN / 1e-3, "kN/mm", kip / inch, "kip/in"};
    case Quantity::Density:
      return {1.0, "kg/m^3", pcf, "lb/ft^3"};
    case Quantity::Modulus:
      return {1e9, "GPa", ksi, "ksi"};
    case Quantity::Stress:
      return {1e6, "MPa", ksi, "ksi"};
    case Quantity::Impulse:
      return {kN, "kN s", kip, "kip s"};
    case Quantity::Damping:
      return {kN, "kN s/m", kipPerFtPerS, "kip s/ft"};
    case Quantity::Time:
      return {ms, "ms", ms, "ms"};
    case Quantity::Frequency:
      return {1.0, "Hz", 1.0, "cps"};
    case Quantity::ForcePerLength:
      return {kN, "kN/m", kip / ft, "kip/ft"};
    case Quantity::SkinFriction:
      return {kN, "kPa", kip / ft2, "ksf"};
    case Quantity::SmithDamping:
      return {1.0, "s/m", 1.0 / ft, "s/ft"};
    case Quantity::Energy:
      return {kN, "kJ", kip * ft, "kip ft"};
  }
  throw std::invalid_argument("DisplayUnit::of: unknown quantity");
}

}  // namespace dm::units
