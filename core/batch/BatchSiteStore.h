#pragma once
//! \file BatchSiteStore.h
//! `deltamatch-cli merge DIR --site FILE.dmsite`: the matched `site:` rows of a merged manifest batch stored in
//! the site, each as its blow's preferred solution "METHOD (batch)" with its results row, the way `site match`
//! stores a match.
//!
//! All or nothing: every row is checked first (a record-file row cannot be stored: a site holds blows of its
//! own; a site row must name a pile, event and blow of this site whose stored record is the one the shard
//! matched), then all are stored in one transaction (SiteDatabase::replaceSolutions), so that a killed merge
//! stores nothing. A blow's earlier solution of the same name (an earlier merge's result of the same method)
//! is replaced, so that a repeated merge adds no copies; the results of `site match` and of the GUI are kept.

#include <vector>

#include <nlohmann/json.hpp>

namespace dm {

class SiteDatabase;

struct BatchSiteStoreResult {
  std::vector<int> storedRows;  //!< manifest rows whose result was stored, in row order
  int replaced = 0;             //!< earlier batch solutions replaced
};

class BatchSiteStore {
 public:
  //! Stores the rows of \p rows (BatchMergeResult::merged["rows"]) that hold a result; failed rows are left
  //! out (the merge reports them). Throws dm::SiteError naming the site and, for each row that cannot be
  //! stored, its number, manifest line and why; nothing is then stored.
  static BatchSiteStoreResult store(SiteDatabase& db, const nlohmann::json& rows);
};

}  // namespace dm
