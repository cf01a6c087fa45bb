#pragma once
//! \file SiteBlowResult.h
//! A matched blow of a site event: its number, its depth and the results row of its reported solution.

#include <cstdint>
#include <optional>

#include "site/SiteResult.h"

namespace dm {

struct SiteBlowResult {
  std::int64_t blowId = 0;
  int number = 0;                 //!< blow number in the event
  std::optional<double> depth_m;  //!< toe depth of the blow, when known
  std::int64_t solutionId = 0;    //!< the solution the result belongs to
  SiteResult result;
};

}  // namespace dm
