#pragma once
//! \file SiteMatchOptions.h
//! Which blows of a site event SiteMatcher matches, and how (the options of `deltamatch-cli match`).

#include "match/BlowMatcher.h"

namespace dm {

struct SiteMatchOptions {
  int every = 1;  //!< match blows 1, 1 + every, 1 + 2 every, ... of the event (by position, in blow order)
  MatchMethod method = MatchMethod::Auto;
  int elements = 10;         //!< soil elements N (3..200, as `match --elements`)
  bool skipMatched = false;  //!< leave out blows that already have a result (resume after a kill)

  //! Throws std::invalid_argument for every < 1 or elements outside 3..200.
  void validate() const;
  //! The request `deltamatch-cli match --method M --elements N` makes.
  [[nodiscard]] MatchRequest request() const;
};

}  // namespace dm
