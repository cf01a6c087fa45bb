#include "batch/BatchMerge.h"

#include <filesystem>
#include <map>
#include <stdexcept>

#include "batch/BatchBlowJson.h"
#include "batch/RowResultFile.h"
#include "record/RecordError.h"

namespace dm {

BatchMergeResult BatchMerge::merge(const std::string& dir, const BatchManifest* manifest) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw std::invalid_argument(dir + ": not a folder");
  std::map<int, nlohmann::json> byRow;  // ordered: the merge does not depend on the folder's listing order
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::optional<int> row = RowResultFile::rowOf(e.path().filename().string());
    if (!row || !e.is_regular_file()) continue;
    std::optional<nlohmann::json> j = RowResultFile::read(e.path());
    if (!j) throw RecordError(e.path().string(), 0, "does not parse as JSON");
    if (j->value("row", -1) != *row || !(j->contains("result") || j->contains("error")))
      throw RecordError(e.path().string(), 0, "not a batch row result (row " + std::to_string(*row) + ")");
    byRow.emplace(*row, std::move(*j));
  }

  BatchMergeResult r;
  if (manifest != nullptr) {
    const int n = static_cast<int>(manifest->rows().size());
    if (!byRow.empty() && byRow.rbegin()->first >= n)
      throw RecordError((fs::path(dir) / RowResultFile::fileName(byRow.rbegin()->first)).string(), 0,
                        "row beyond the manifest's " + std::to_string(n) + " rows (" + manifest->path() + ")");
    for (const ManifestRow& row : manifest->rows()) {
      const auto it = byRow.find(row.index);
      if (it == byRow.end()) {
        r.missingRows.push_back(row.index);
      } else if (it->second.value("manifest_row", nlohmann::json()) != row.toJson()) {
        r.staleRows.push_back(row.index);
        r.missingRows.push_back(row.index);
        byRow.erase(it);
      }
    }
  }
  nlohmann::json rows = nlohmann::json::array();
  nlohmann::json summary = nlohmann::json::array();
  for (auto& [row, j] : byRow) {
    if (j.contains("result")) {
      nlohmann::json s = capacitySummaryJson(j["result"]);
      s["row"] = row;
      summary.push_back(std::move(s));
    } else {
      r.failedRows.push_back(row);
    }
    rows.push_back(std::move(j));
  }
  r.merged["rows"] = std::move(rows);
  r.merged["capacity_by_blow"] = std::move(summary);
  r.merged["failed_rows"] = r.failedRows;
  if (manifest != nullptr) {
    r.merged["manifest_rows"] = manifest->rows().size();
    r.merged["missing_rows"] = r.missingRows;
  }
  return r;
}

}  // namespace dm
