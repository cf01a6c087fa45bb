#include "batch/BatchSiteStore.h"

#include <filesystem>
#include <stdexcept>
#include <string>

#include "batch/SiteBlowRef.h"
#include "common/TextFingerprint.h"
#include "project/ProjectFile.h"
#include "quality/QualityStatus.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"

namespace dm {

namespace {

//! The row's solution as the site's parser reads it: the stored blow (its record) with the row's solution object,
//! read back by the project file's parser, so that a bad solution object is refused as a bad project would be.
ProjectSolution rowSolution(const SiteDatabase& db, const SiteBlow& blow, const nlohmann::json& solution,
                            const std::string& where) {
  nlohmann::json j = ProjectFile::blowToJson(blow.blow, "", true);
  j["solutions"] = nlohmann::json::array({solution});
  const std::string folder = std::filesystem::absolute(db.path()).parent_path().string();
  ProjectBlow parsed = ProjectFile::blowFromJson(j, db.path(), where, folder);
  if (parsed.solutions.size() != 1 || !parsed.solutions.front().hasResults)
    throw std::invalid_argument("the row's site solution has no results");
  return parsed.solutions.front();
}

}  // namespace

BatchSiteStoreResult BatchSiteStore::store(SiteDatabase& db, const nlohmann::json& rows) {
  std::vector<std::string> problems;
  std::vector<SiteSolutionWrite> writes;
  BatchSiteStoreResult out;
  for (const nlohmann::json& j : rows) {
    const int row = j.value("row", -1);
    const std::string where =
        "row " + std::to_string(row) + " (manifest line " + std::to_string(j.value("line", 0)) + ")";
    const nlohmann::json cells = j.value("manifest_row", nlohmann::json::object());
    const std::string record = cells.is_object() ? cells.value("record", std::string()) : std::string();
    if (!SiteBlowRef::isSiteRecord(record)) {
      problems.push_back(where + ": '" + record +
                         "' is a record file, not a site: row, and a site stores results of its own blows only "
                         "(add the record with `site add-blows` and name it site:FILE.dmsite#PILE/EVENT/BLOW)");
      continue;
    }
    if (!j.contains("result")) continue;  // a failed row: nothing to store (the merge reports it)
    try {
      const nlohmann::json site = j.value("site", nlohmann::json());
      if (!site.is_object()) throw std::invalid_argument("the row file has no site solution");
      const SiteBlowRef ref = SiteBlowRef::parse(record, {});
      const std::int64_t blowId = ref.findBlow(db);
      if (textFingerprint(db.recordText(blowId)) != site.at("record_fingerprint").get<std::string>())
        throw std::invalid_argument(ref.describe() + " has another record in " + db.path() +
                                    " than the one matched in " + site.value("site", std::string("the shard's site")));
      const SiteBlow blow = db.loadBlow(blowId);
      SiteSolutionWrite w;
      w.blowId = blowId;
      w.solution = rowSolution(db, blow, site.at("solution"), where);
      SiteResult result = SiteResult::of(w.solution, blow.blow.record.pile);
      result.dataQuality = qualityStatusFromString(j.at("result").at("data_quality").at("status").get<std::string>());
      w.result = result;
      writes.push_back(std::move(w));
      out.storedRows.push_back(row);
    } catch (const std::exception& e) {
      problems.push_back(where + ": " + e.what());
    }
  }
  if (!problems.empty()) {
    std::string list;
    for (const std::string& p : problems) list += (list.empty() ? "" : "; ") + p;
    throw SiteError(db.path(), "nothing stored: " + list);
  }
  out.replaced = db.replaceSolutions(writes);
  return out;
}

}  // namespace dm
