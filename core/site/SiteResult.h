#pragma once
//! \file SiteResult.h
//! The results row of a stored solution: the numbers a site listing shows without evaluating the soil again.

#include <optional>
#include <string>

#include "match/Solution.h"
#include "pile/PileModel.h"
#include "quality/QualityStatus.h"

namespace dm {

struct SiteResult {
  double capacity_N = 0.0;                   //!< R_o = S_o + S_p (Solution::capacity)
  double shaft_N = 0.0;                      //!< static shaft (Solution::shaftCapacity)
  double toe_N = 0.0;                        //!< static toe (Solution::toeCapacity)
  double smithShaft_spm = 0.0;               //!< J_s (ResultsTable)
  double smithToe_spm = 0.0;                 //!< J_t
  double quakeShaft_m = 0.0;                 //!< Q_s
  double quakeToe_m = 0.0;                   //!< Q_t
  double matchQuality = 0.0;                 //!< MQ
  std::optional<QualityStatus> dataQuality;  //!< of the blow's record, when screened
  std::string softwareVersion;               //!< of the DeltaMatch that stored it

  //! The numbers of \p solution found on a record of \p pile (the Z for ResultsTable). NaN for J and Q
  //! where they do not apply (no shaft or toe resistance). Throws std::invalid_argument for an empty pile
  //! or invalid soil.
  [[nodiscard]] static SiteResult of(const Solution& solution, const PileModel& pile);
};

}  // namespace dm
