#pragma once
//! \file QualityCheck.h
//! One data-quality check of one blow: what was measured, against which limit, and what it means.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "quality/LimitRule.h"
#include "quality/QualityStatus.h"

namespace dm {

//! The result of one named check. The names are a contract (CLI JSON, tests, GUI): proportionality,
//! force_agreement, motion_agreement, velocity_drift, clipping, loose_gauge, pretrigger, sampling,
//! wave_speed, ru_over_fmx, mobilization.
struct QualityCheck {
  std::string name;
  QualityStatus status = QualityStatus::Pass;
  double value = 0.0;  //!< the measured quantity (NaN when the check could not be evaluated)
  //! The limit the value was held against, the same kind of number as the value (the fail limit when failed,
  //! else the warn limit). For LimitRule::Within the band edge on the value's side (bandLow or bandHigh).
  double limit = 0.0;
  LimitRule rule = LimitRule::AtMost;  //!< how value is held against limit; the status follows from it
  //! LimitRule::Within: the allowed band of the value (the fail band when failed, else the warn band).
  double bandLow = std::numeric_limits<double>::quiet_NaN();
  double bandHigh = std::numeric_limits<double>::quiet_NaN();  //!< see bandLow
  std::string unit;  //!< unit of value, limit and band ("ratio", "s", "samples", ...), SI
  //! One sentence: what the value means and what to do in the field.
  std::string message;
  std::vector<std::string> channels;   //!< channels at fault ("F1", "A2"), empty when none or all
  std::optional<double> faultStart_s;  //!< start of the time range at fault (t = 0 at impact)
  std::optional<double> faultEnd_s;    //!< end of the time range at fault
};

}  // namespace dm
