#pragma once
//! \file SiteBlowSummary.h
//! A blow as listed (no record read): its number, depth and whether a matched result is stored.

#include <cstdint>
#include <optional>

namespace dm {

struct SiteBlowSummary {
  std::int64_t id = 0;
  int number = 0;
  std::optional<double> depth_m;
  bool hasResult = false;  //!< at least one of its solutions has results
};

}  // namespace dm
