#pragma once
//! \file CalculatorInput.h
//! One input of a field calculator's declarative description (CalculatorSpec).

#include <limits>
#include <optional>
#include <string>

#include "units/Quantity.h"

namespace dm {

//! One input of a calculator: what the CLI offers as option `--<key>` and the dialog as a field.
struct CalculatorInput {
  //! What the user gives.
  enum class Kind {
    Value,   //!< one number in the display unit of #quantity
    Record,  //!< samples "t (ms), value" (CLI: a CSV file; dialog: pasted lines), value in #quantity
  };

  std::string key;    //!< identifier: the CLI option without "--" ("wave-speed")
  std::string label;  //!< name with symbol ("Wave speed c"); error messages start with it
  units::Quantity quantity = units::Quantity::None;  //!< unit kind (of the value column for records)
  Kind kind = Kind::Value;                           //!< number or record
  bool required = false;                             //!< the calculator cannot run without it
  std::optional<double> defaultSi;                   //!< SI value used when it is not given
  //! The values the calculation accepts [SI]: lowerSi < v (or <= with #lowerInclusive) and v <= upperSi.
  //! Descriptive (the defaults are checked against them); the engine's own checks give the error messages.
  double lowerSi = -std::numeric_limits<double>::infinity();
  bool lowerInclusive = true;                                //!< whether lowerSi itself is accepted
  double upperSi = std::numeric_limits<double>::infinity();  //!< largest accepted value [SI]
  std::string help;                                          //!< what the input is used for

  //! True if \p valueSi is finite and within the bounds.
  [[nodiscard]] bool accepts(double valueSi) const;
};

}  // namespace dm
