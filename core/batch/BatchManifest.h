#pragma once
//! \file BatchManifest.h
//! The manifest of a cluster-ready batch (`deltamatch-cli batch --manifest`): a CSV file with a header and
//! one row per blow. Columns: `record` (required; a record path relative to the manifest's folder, or a blow of
//! a site database, `site:FILE.dmsite#PILE/EVENT/BLOW`: SiteBlowRef), `method` (auto|thesis) and `elements` (N),
//! both optional, an empty cell meaning the command's default.

#include <string>
#include <vector>

#include "batch/ManifestRow.h"

namespace dm {

class BatchManifest {
 public:
  //! Reads \p path. Throws dm::RecordError naming the file, the line and the problem: no `record` column,
  //! unknown or repeated columns, a row with the wrong number of cells, an empty record, a malformed `site:`
  //! record (SiteBlowRef::parse: the site file, pile, event and blow are looked up when the row is run), a bad
  //! method or elements value, no rows at all.
  //! Blank lines are skipped; they do not count as rows.
  static BatchManifest read(const std::string& path);

  [[nodiscard]] const std::string& path() const { return m_path; }
  [[nodiscard]] const std::vector<ManifestRow>& rows() const { return m_rows; }

 private:
  std::string m_path;
  std::vector<ManifestRow> m_rows;
};

}  // namespace dm
