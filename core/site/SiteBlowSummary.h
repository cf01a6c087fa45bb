#pragma once
//! \file SiteBlowSummary.h
//! A blow as listed (no record read): its number, depth, whether a matched result is stored and the
//! capacity and match quality of that result (what the GUI's blow navigator shows of 10^4 blows).

#include <cstdint>
#include <optional>

#include "quality/QualityStatus.h"

namespace dm {

struct SiteBlowSummary {
  std::int64_t id = 0;
  int number = 0;
  std::optional<double> depth_m;
  bool hasResult = false;  //!< at least one of its solutions has results
  //! R_o and MQ of the results of the preferred solution, else of the last stored one with results.
  std::optional<double> capacity_N;
  std::optional<double> matchQuality;
  std::optional<QualityStatus> dataQuality;  //!< the record's screen, when screened
};

}  // namespace dm
