// deltamatch-cli merge DIR --json OUT [--manifest FILE.csv]
//
// The per-row result files of `batch --manifest` (any number of shards, one folder) as one JSON in manifest
// row order. The rules are in core/batch/BatchMerge; this is argument parsing and the exit code.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "CliCommands.h"
#include "batch/BatchManifest.h"
#include "batch/BatchMerge.h"

namespace dm::cli {

namespace {

struct MergeArgs {
  std::string dir;
  std::string json;
  std::string manifest;
};

std::string rowList(const std::vector<int>& rows) {
  std::string list;
  for (const int r : rows) list += (list.empty() ? "" : ", ") + std::to_string(r);
  return list;
}

}  // namespace

void registerMerge(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("merge", "Combine the per-row results of batch --manifest into one JSON, in row order");
  auto a = std::make_shared<MergeArgs>();
  cmd->add_option("DIR", a->dir, "folder of row-NNNNNN.json files (batch --manifest ... --out DIR)")->required();
  cmd->add_option("--json", a->json, "output JSON")->required();
  cmd->add_option("--manifest", a->manifest,
                  "the manifest: report rows without a result (missing_rows) and exit 2 if there are any");
  cmd->callback([a] {
    std::optional<BatchManifest> manifest;
    if (!a->manifest.empty()) manifest = BatchManifest::read(a->manifest);
    const BatchMergeResult r = BatchMerge::merge(a->dir, manifest ? &*manifest : nullptr);
    writeFileAtomically(a->json, r.merged.dump(2) + "\n");
    std::cout << "merged " << r.merged["rows"].size() << " rows (" << r.merged["capacity_by_blow"].size()
              << " matched, " << r.failedRows.size() << " failed";
    if (manifest) std::cout << ", " << r.missingRows.size() << " missing of " << manifest->rows().size();
    std::cout << "); wrote " << a->json << "\n";
    std::string problems;
    if (!r.staleRows.empty())
      problems += "row(s) " + rowList(r.staleRows) + " hold results of another manifest row (counted as missing); ";
    if (!r.missingRows.empty()) problems += "row(s) " + rowList(r.missingRows) + " missing; ";
    if (!r.failedRows.empty()) problems += "row(s) " + rowList(r.failedRows) + " failed; ";
    if (!problems.empty()) throw InputError(problems.substr(0, problems.size() - 2) + " (see " + a->json + ")");
  });
}

}  // namespace dm::cli
