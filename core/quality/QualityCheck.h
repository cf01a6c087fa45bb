#pragma once
//! \file QualityCheck.h
//! One data-quality check of one blow: what was measured, against which limit, and what it means.

#include <optional>
#include <string>
#include <vector>

#include "quality/QualityStatus.h"

namespace dm {

//! The result of one named check. The names are a contract (CLI JSON, tests, GUI): proportionality,
//! force_agreement, motion_agreement, velocity_drift, clipping, loose_gauge, pretrigger, sampling,
//! wave_speed, ru_over_fmx, mobilization.
struct QualityCheck {
  std::string name;
  QualityStatus status = QualityStatus::Pass;
  double value = 0.0;  //!< the measured quantity (NaN when the check could not be evaluated)
  double limit = 0.0;  //!< the limit the value was held against (the fail limit when failed, else warn)
  std::string unit;    //!< unit of value and limit ("ratio", "ms", "samples", ...), SI
  //! One sentence: what the value means and what to do in the field.
  std::string message;
  std::vector<std::string> channels;   //!< channels at fault ("F1", "A2"), empty when none or all
  std::optional<double> faultStart_s;  //!< start of the time range at fault (t = 0 at impact)
  std::optional<double> faultEnd_s;    //!< end of the time range at fault
};

}  // namespace dm
