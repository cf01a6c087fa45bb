// deltamatch-cli merge DIR [--json OUT] [--site FILE.dmsite] [--manifest FILE.csv]  (--json and/or --site)
//
// The per-row result files of `batch --manifest` (any number of shards, one folder) as one JSON in manifest
// row order, and/or the matched site: rows stored in a site database. The rules are in core/batch/BatchMerge
// and core/batch/BatchSiteStore; this is argument parsing and the exit code.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "CliCommands.h"
#include "DeltaMatchVersion.h"
#include "batch/BatchManifest.h"
#include "batch/BatchMerge.h"
#include "batch/BatchSiteStore.h"
#include "site/SiteDatabase.h"

namespace dm::cli {

namespace {

struct MergeArgs {
  std::string dir;
  std::string json;
  std::string site;
  std::string manifest;
};

std::string rowList(const std::vector<int>& rows) {
  std::string list;
  for (const int r : rows) list += (list.empty() ? "" : ", ") + std::to_string(r);
  return list;
}

}  // namespace

void registerMerge(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge",
      "Combine the per-row results of batch --manifest into one JSON, in row order, and/or store the "
      "site: rows' results in their site");
  auto a = std::make_shared<MergeArgs>();
  cmd->add_option("DIR", a->dir, "folder of row-NNNNNN.json files (batch --manifest ... --out DIR)")->required();
  cmd->add_option("--json", a->json, "output JSON");
  cmd->add_option("--site", a->site,
                  "store each matched site: row's result in this site as its blow's preferred solution "
                  "\"METHOD (batch)\", replacing that blow's earlier one (all rows in one transaction; record-file "
                  "rows are refused)");
  cmd->add_option("--manifest", a->manifest,
                  "the manifest: report rows without a result (missing_rows) and exit 2 if there are any");
  cmd->callback([a] {
    if (a->json.empty() && a->site.empty()) throw InputError("merge needs --json OUT, --site FILE.dmsite or both");
    std::optional<BatchManifest> manifest;
    if (!a->manifest.empty()) manifest = BatchManifest::read(a->manifest);
    const BatchMergeResult r = BatchMerge::merge(a->dir, manifest ? &*manifest : nullptr);
    if (!a->json.empty()) writeFileAtomically(a->json, r.merged.dump(2) + "\n");
    std::cout << "merged " << r.merged["rows"].size() << " rows (" << r.merged["capacity_by_blow"].size()
              << " matched, " << r.failedRows.size() << " failed";
    if (manifest) std::cout << ", " << r.missingRows.size() << " missing of " << manifest->rows().size();
    std::cout << ")";
    if (!a->json.empty()) std::cout << "; wrote " << a->json;
    std::cout << "\n";
    if (!a->site.empty()) {
      SiteDatabase db = SiteDatabase::open(a->site, DM_VERSION_STRING);
      const BatchSiteStoreResult stored = BatchSiteStore::store(db, r.merged["rows"]);
      std::cout << "stored " << stored.storedRows.size() << " results in " << a->site << " (" << stored.replaced
                << " earlier batch results replaced)\n";
    }
    std::string problems;
    if (!r.staleRows.empty())
      problems += "row(s) " + rowList(r.staleRows) + " hold results of another manifest row (counted as missing); ";
    if (!r.missingRows.empty()) problems += "row(s) " + rowList(r.missingRows) + " missing; ";
    if (!r.failedRows.empty()) problems += "row(s) " + rowList(r.failedRows) + " failed; ";
    if (!problems.empty())
      throw InputError(problems.substr(0, problems.size() - 2) +
                       (a->json.empty() ? std::string() : " (see " + a->json + ")"));
  });
}

}  // namespace dm::cli
