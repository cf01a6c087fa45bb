#pragma once
//! \file BatchMerge.h
//! `deltamatch-cli merge`: the per-row result files of a manifest batch (RowResultFile) combined into one
//! JSON in manifest row order, whatever shards wrote them.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch/BatchManifest.h"

namespace dm {

struct BatchMergeResult {
  //! {rows: [the row files in row order], capacity_by_blow: [{row, blow, record, capacity_N, ...} of the
  //! matched rows], failed_rows: [row, ...]} and, with a manifest, missing_rows: [row, ...]. Nothing in it
  //! names the folder, so merges of the same results in different folders are byte for byte the same.
  nlohmann::json merged;
  std::vector<int> failedRows;   //!< rows whose file records an error
  std::vector<int> missingRows;  //!< manifest rows without a file (with a manifest only)
  std::vector<int> staleRows;    //!< files whose manifest row differs from the manifest's (with a manifest only)
};

class BatchMerge {
 public:
  //! Reads every row-NNNNNN.json in \p dir (other files are ignored). With \p manifest, the rows are the
  //! manifest's: a row without a file is missing, a file of another manifest row (the cells differ) is
  //! stale and counted as missing, a file beyond the manifest's rows is an error. Throws dm::RecordError
  //! naming a file that does not parse or is not a row result, std::invalid_argument if \p dir is no folder.
  static BatchMergeResult merge(const std::string& dir, const BatchManifest* manifest = nullptr);
};

}  // namespace dm
