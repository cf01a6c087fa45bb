#pragma once
//! \file SiteMatcher.h
//! Matches the blows of a site event with BlowMatcher and stores each solution with its results row.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "match/BlowMatcher.h"
#include "project/Project.h"
#include "site/SiteBlowResult.h"
#include "site/SiteMatchOptions.h"

namespace dm {

class SiteDatabase;

class SiteMatcher {
 public:
  //! Called after each blow is stored, with the blow's number and its result.
  using BlowDone = std::function<void(const SiteBlowResult&)>;

  //! Throws std::invalid_argument for invalid options.
  explicit SiteMatcher(SiteMatchOptions options);

  //! Matches every options.every-th blow of event \p eventId (its stored record, markers and conditioning,
  //! as `deltamatch-cli match` would with the same method and elements) and stores the match as the blow's
  //! preferred solution with its results (the data-quality status of MatchDataQuality). One transaction per
  //! blow: a kill loses at most the blow in progress. Returns the blows matched. Throws dm::SiteError for a
  //! missing event; a record that cannot be conditioned is a dm::RecordError naming the site and the blow.
  std::vector<SiteBlowResult> matchEvent(SiteDatabase& db, std::int64_t eventId, const BlowDone& done = {}) const;

  //! The solution a site stores for \p report: its soil and quality, method toString(report.method), name
  //! "METHOD (\p origin)" ("site match" here, "batch" for a merged manifest batch), preferred, with results.
  [[nodiscard]] static ProjectSolution solutionOf(const MatchReport& report, const std::string& origin);

 private:
  SiteMatchOptions m_options;
};

}  // namespace dm
