#pragma once
//! \file DisplayQuantity.h
//! One physical quantity at the GUI edge: its display unit and SI factor in each unit system.

#include <QString>

#include "units/Quantity.h"
#include "units/Units.h"

namespace dm {

//! A display unit per unit system. The engine works in SI; values are converted only when they are shown
//! or read (SI value = display value x factor). The labels are those of `deltamatch-cli calc`.
struct DisplayQuantity {
  double siFactor = 1.0;     //!< SI value of one display unit in the SI system (1e-3 for mm)
  const char* siLabel = "";  //!< label in the SI system ("mm")
  double usFactor = 1.0;     //!< SI value of one display unit in the US customary system (0.0254 for in)
  const char* usLabel = "";  //!< label in the US customary system ("in")

  //! The display units of \p quantity (core's units::DisplayUnit table, which the CLI uses too).
  [[nodiscard]] static DisplayQuantity of(units::Quantity quantity);
  //! SI value of one display unit in \p system.
  [[nodiscard]] double factor(units::System system) const;
  //! The unit label in \p system, with "^2" / "^3" shown as superscripts ("in²"); empty for pure numbers.
  [[nodiscard]] QString label(units::System system) const;
};

}  // namespace dm
