#pragma once
//! \file RowResultFile.h
//! The per-row result files of a manifest batch: DIR/row-NNNNNN.json (the 0-based manifest row, six digits
//! or more), one per blow, written atomically, so that shards never share a file and a killed run leaves
//! only complete files behind.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "batch/ManifestRow.h"

namespace dm {

class RowResultFile {
 public:
  //! "row-000042.json" for row 42.
  static std::string fileName(int row);
  //! The row of a fileName(); nullopt for any other name (e.g. AtomicFile's temporary files).
  static std::optional<int> rowOf(std::string_view fileName);
  //! The match options that decide a row's result: method, elements, pile_model, lumped_pile_masses,
  //! embedment_m (null: not given).
  static nlohmann::json optionsJson(const MatchRequest& request);
  //! {row, line, manifest_row (the cells as written), record (the resolved path), options (optionsJson)}; the
  //! runner adds either result (the blow's batchBlowJson object, without runtime_s, so that the file does not depend on
  //! the machine or the load) or error (why the blow could not be matched).
  static nlohmann::json make(const ManifestRow& row, const MatchRequest& request);
  //! The file's JSON; nullopt if it is missing or does not parse as a JSON object.
  static std::optional<nlohmann::json> read(const std::filesystem::path& file);
  //! True if \p j is the finished result of \p row matched with \p request: same row, manifest cells and
  //! options, and a result (not an error).
  static bool isFinished(const nlohmann::json& j, const ManifestRow& row, const MatchRequest& request);
};

}  // namespace dm
