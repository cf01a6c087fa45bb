#pragma once
//! \file CalculatorOutput.h
//! One output of a field calculator's declarative description (CalculatorSpec).

#include <string>

#include "units/Quantity.h"

namespace dm {

//! One result of a calculator: a row of the CLI's text and the dialog's table, a key of the CLI's JSON.
struct CalculatorOutput {
  std::string key;                                   //!< JSON key, carrying the SI unit ("f1_Hz")
  std::string label;                                 //!< shown name with the equation ("f1 = c/(4L), free pile (B.8)")
  units::Quantity quantity = units::Quantity::None;  //!< display unit kind
  bool yesNo = false;  //!< a condition: the value is 1 (yes) or 0 (no), shown as yes/no, JSON true/false
};

}  // namespace dm
