#pragma once
//! \file SiteSummary.h
//! All piles of a site against their required capacity, worst first.

#include <vector>

#include "site/SitePileVerdict.h"

namespace dm {

class SiteDatabase;

class SiteSummary {
 public:
  //! The verdict of every pile of \p db.
  explicit SiteSummary(const SiteDatabase& db);
  //! From verdicts already made (tests).
  explicit SiteSummary(std::vector<SitePileVerdict> verdicts);

  //! Worst first: by capacity / required ascending; piles without a ratio (no requirement or no result)
  //! after them, by name.
  [[nodiscard]] const std::vector<SitePileVerdict>& verdicts() const { return m_verdicts; }
  [[nodiscard]] int passing() const;  //!< piles with ratio >= 1
  [[nodiscard]] int failing() const;  //!< piles with ratio < 1

 private:
  void sort();
  std::vector<SitePileVerdict> m_verdicts;
};

}  // namespace dm
