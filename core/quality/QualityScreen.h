#pragma once
//! \file QualityScreen.h
//! Data-quality screening of one blow (issue #15): the field checks of PDA practice and ASTM D4945 on
//! the individual channels and the conditioned signals, and the post-match plausibility checks.

#include "quality/QualityLimits.h"
#include "quality/QualityReport.h"
#include "quality/ScreenOptions.h"
#include "record/BlowSignals.h"
#include "record/Record.h"

namespace dm {

//! Runs the checks. Each check always appears in the report (pass with a NaN value and a message saying
//! why when it cannot be judged, e.g. one strain channel only), in the order of the contract:
//! proportionality, force_agreement, motion_agreement, velocity_drift, clipping, loose_gauge,
//! pretrigger, sampling, wave_speed, then calibration (the replay factors of the conditioning, warned
//! outside 0.97 .. 1.03); addMatchChecks() appends ru_over_fmx and mobilization.
class QualityScreen {
 public:
  //! Validates the limits (std::invalid_argument).
  explicit QualityScreen(QualityLimits limits = {});
  [[nodiscard]] const QualityLimits& limits() const { return m_limits; }
  //! Screens \p blow = condition(record, options.conditioning).
  [[nodiscard]] QualityReport screen(const Record& record, const BlowSignals& blow,
                                     const ScreenOptions& options = {}) const;
  //! Appends ru_over_fmx (R_o / FMX) and mobilization (max toe displacement / toe quake).
  void addMatchChecks(QualityReport& report, const MatchScreenInput& match) const;

 private:
  QualityLimits m_limits;
};

}  // namespace dm
