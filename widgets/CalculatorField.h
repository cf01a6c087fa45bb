#pragma once
//! \file CalculatorField.h
//! Description of one input of a field calculator form (CalculatorForm).

#include <optional>

#include <QString>

#include "widgets/DisplayQuantity.h"

namespace dm {

//! One input of a calculator: a number, or a short record pasted as "t (ms), value" lines.
struct CalculatorField {
  //! What the user enters.
  enum class Kind {
    Value,   //!< one number in the display unit of #quantity
    Record,  //!< lines "t, value": t in ms (both systems), value in the display unit of #quantity
  };

  QString key;                      //!< identifier, the `deltamatch-cli calc` option without "--" ("wave-speed")
  QString label;                    //!< shown name with symbol ("Wave speed c"); error messages start with it
  DisplayQuantity quantity;         //!< unit of the value (of the value column for records)
  bool required = false;            //!< the calculator cannot run without it
  std::optional<double> defaultSi;  //!< SI value used when left empty (shown as placeholder)
  QString hint;                     //!< tooltip: what the input is used for
  Kind kind = Kind::Value;          //!< number or record
};

}  // namespace dm
