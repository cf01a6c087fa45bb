#pragma once
//! \file Quantity.h
//! The kinds of physical quantity that the user-facing edges read and show (DisplayUnit gives their units).

namespace dm::units {

//! A physical quantity as entered or shown at an edge (CLI, GUI); DisplayUnit::of gives its display units.
enum class Quantity {
  None,            //!< a pure number
  Length,          //!< m | ft
  SmallLength,     //!< mm | in (quakes, sets)
  Velocity,        //!< m/s | ft/s
  Force,           //!< kN | kip (weights too)
  Area,            //!< m^2 | in^2
  Stiffness,       //!< kN/mm | kip/in
  Density,         //!< kg/m^3 | lb/ft^3
  Modulus,         //!< GPa | ksi
  Stress,          //!< MPa | ksi
  Impulse,         //!< kN s | kip s
  Damping,         //!< kN s/m | kip s/ft
  Time,            //!< ms in both systems
  Frequency,       //!< Hz | cps
  ForcePerLength,  //!< kN/m | kip/ft (unit shaft resistance per length)
  SkinFriction,    //!< kPa | ksf (unit shaft resistance per shaft area)
  SmithDamping,    //!< s/m | s/ft (Smith damping factor J = d / R_u)
  Energy,          //!< kJ | kip ft
};

}  // namespace dm::units
