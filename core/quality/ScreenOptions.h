#pragma once
//! \file ScreenOptions.h
//! What the user knows about a blow beyond the record: the conditioning used and the observed set.

#include <optional>

#include "record/Conditioning.h"

namespace dm {

//! Inputs of QualityScreen::screen() besides record and blow.
struct ScreenOptions {
  ConditioningParams conditioning;   //!< as used for the blow (channel switches are ignored per channel)
  std::optional<double> finalSet_m;  //!< observed permanent set of this blow (e.g. 25.4 mm / blow count)
};

//! What a match tells the post-match checks.
struct MatchScreenInput {
  double capacity_N = 0.0;                     //!< R_o of the solution
  double fmx_N = 0.0;                          //!< FMX of the blow (total force)
  std::optional<double> maxToeDisplacement_m;  //!< max toe displacement of the solution
  double toeQuake_m = 0.0;                     //!< toe quake of the solution
};

}  // namespace dm
