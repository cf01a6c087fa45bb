#pragma once
//! \file ViewUnits.h
//! Display units of the analysis views (Delta, match, run monitor) in one unit system.

#include <QString>

#include "units/Units.h"
#include "widgets/EigenSeriesData.h"

namespace dm {

//! SI value of one display unit per quantity and its label: SI kN, mm, m, m/s; US kip, in, ft, ft/s.
//! Time is shown in ms in both systems.
struct ViewUnits {
  //! The units of \p s.
  explicit ViewUnits(units::System s = units::System::SI);

  units::System system;  //!< the unit system
  double force;          //!< N per display force unit
  double small;          //!< m per display displacement unit
  double depth;          //!< m per display depth unit
  double velocity;       //!< m/s per display velocity unit
  QString forceName;     //!< "kN" or "kip"
  QString smallName;     //!< "mm" or "in"
  QString depthName;     //!< "m" or "ft"
  QString velocityName;  //!< "m/s" or "ft/s"

  //! N to display force (y = N / force).
  [[nodiscard]] SeriesMap forceMap() const { return {1.0 / force, 0.0}; }
  //! m to display displacement.
  [[nodiscard]] SeriesMap smallMap() const { return {1.0 / small, 0.0}; }
  //! m to display depth.
  [[nodiscard]] SeriesMap depthMap() const { return {1.0 / depth, 0.0}; }
  //! s to ms.
  [[nodiscard]] static SeriesMap msMap() { return {1.0 / units::ms, 0.0}; }
  //! "123.4 kN" with \p digits decimals.
  [[nodiscard]] QString forceText(double n, int digits = 1) const;
};

}  // namespace dm
