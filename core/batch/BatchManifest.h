#pragma once
//! \file BatchManifest.h
//! The manifest of a cluster-ready batch (`deltamatch-cli batch --manifest`): a CSV file with a header and
//! one row per blow. Columns: `record` (required; a record path relative to the manifest's folder),
//! `method` (auto|thesis) and `elements` (N), both optional, an empty cell meaning the command's default.

#include <string>
#include <vector>

#include "batch/ManifestRow.h"

namespace dm {

class BatchManifest {
 public:
  //! Reads \p path. Throws dm::RecordError naming the file, the line and the problem: no `record` column,
  //! unknown or repeated columns, a row with the wrong number of cells, an empty record, a bad method or
  //! elements value, a `site:` record (needs the site database, not supported yet), no rows at all.
  //! Blank lines are skipped; they do not count as rows.
  static BatchManifest read(const std::string& path);

  [[nodiscard]] const std::string& path() const { return m_path; }
  [[nodiscard]] const std::vector<ManifestRow>& rows() const { return m_rows; }

 private:
  std::string m_path;
  std::vector<ManifestRow> m_rows;
};

}  // namespace dm
