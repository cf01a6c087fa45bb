#pragma once
//! \file SiteCapacityProfile.h
//! Capacity against depth over the initial drive of a pile (an iCAP-like log): R_o, shaft and toe of each
//! matched blow of the pile's end-of-drive event that has a depth, by depth.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "site/SiteBlowResult.h"

namespace dm {

class SiteDatabase;

struct SiteCapacityProfile {
  std::string pileName;
  std::string eventDate;                     //!< of the end-of-drive event ("" when the pile has none)
  std::optional<double> requiredCapacity_N;  //!< of the pile
  std::vector<SiteBlowResult> blows;         //!< matched blows with a depth, by increasing depth

  //! The profile of pile \p pileId: its first end-of-drive event (by date). A pile without one, or whose
  //! blows have no depth, gives no blows. Throws dm::SiteError for a missing pile.
  [[nodiscard]] static SiteCapacityProfile of(const SiteDatabase& db, std::int64_t pileId);
};

}  // namespace dm
