#pragma once
//! \file ManifestRow.h
//! One blow of a batch manifest (BatchManifest): the record (a file, or a blow of a site database) and the
//! per-row match options.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "batch/SiteBlowRef.h"
#include "match/BlowMatcher.h"

namespace dm {

struct ManifestRow {
  int index = 0;                      //!< 0-based among the manifest's data rows: the row's identity
  int line = 0;                       //!< 1-based line of the manifest file
  std::string record;                 //!< the `record` cell as written
  std::string recordPath;             //!< record resolved against the manifest's folder (a site row: the site file)
  std::optional<SiteBlowRef> site;    //!< the blow of a `site:` record; nullopt: a record file
  std::optional<MatchMethod> method;  //!< the `method` cell; nullopt: empty or no such column
  std::optional<int> elements;        //!< the `elements` cell; nullopt: empty or no such column

  //! The row as written: {record[, method][, elements]} (the cells given), for the result files.
  [[nodiscard]] nlohmann::json toJson() const;
  //! \p base with this row's method and elements where the row gives them.
  [[nodiscard]] MatchRequest request(const MatchRequest& base) const;
};

}  // namespace dm
