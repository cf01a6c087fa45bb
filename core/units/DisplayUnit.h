#pragma once
//! \file DisplayUnit.h
//! The display unit of a physical quantity in each unit system, with its SI factor.

#include "units/Quantity.h"
#include "units/Units.h"

namespace dm::units {

//! A display unit per unit system. The engine works in SI; values are converted only where they are read
//! or shown (SI value = display value x factor). Labels are plain text ("m^2"); a GUI may prettify them.
struct DisplayUnit {
  double siFactor = 1.0;     //!< SI value of one display unit in the SI system (1e-3 for mm)
  const char* siLabel = "";  //!< label in the SI system ("mm"); static storage
  double usFactor = 1.0;     //!< SI value of one display unit in the US customary system (0.0254 for in)
  const char* usLabel = "";  //!< label in the US customary system ("in"); static storage

  //! The display units of \p quantity: the one table the CLI calculators and the GUI share.
  [[nodiscard]] static DisplayUnit of(Quantity quantity);
  //! SI value of one display unit in \p system.
  [[nodiscard]] double factor(System system) const { return system == System::US ? usFactor : siFactor; }
  //! The plain-text label in \p system; empty for pure numbers.
  [[nodiscard]] const char* label(System system) const { return system == System::US ? usLabel : siLabel; }
};

}  // namespace dm::units
