#pragma once
//! \file MatchDataQuality.h
//! The data-quality verdict that goes with a match (match --json, batch): the screening of the blow plus
//! the post-match checks ru_over_fmx and mobilization, and one warning line per flagged check.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "match/Solution.h"
#include "quality/QualityLimits.h"
#include "quality/QualityReport.h"
#include "quality/ScreenOptions.h"
#include "record/BlowSignals.h"
#include "record/Record.h"

namespace dm {

//! What a match report carries about the data behind it.
struct MatchDataQuality {
  QualityReport report;               //!< blow checks, then ru_over_fmx and mobilization
  std::vector<std::string> warnings;  //!< "clipping fail: ..." for every warned or failed check, worst first

  //! Screens \p blow = condition(record, options.conditioning) and judges \p solution (matched with \p elements soil
  //! elements): R_o against FMX, and the toe displacement of one more analysis of the solution against its toe quake.
  static MatchDataQuality assess(const Record& record, const BlowSignals& blow, const Solution& solution, int elements,
                                 const QualityLimits& limits = {}, const ScreenOptions& options = {});
  //! {"status", "checks": the warned and failed checks}.
  [[nodiscard]] nlohmann::json toJson() const;
  //! "data quality: fail (clipping A1, A2; ru_over_fmx)" or "data quality: pass".
  [[nodiscard]] std::string capacityNote() const;
};

}  // namespace dm
