#include "batch/ShardRunner.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "batch/BatchBlowJson.h"
#include "batch/RowResultFile.h"
#include "common/AtomicFile.h"
#include "common/ParallelFor.h"
#include "common/TextFingerprint.h"
#include "project/ProjectFile.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "site/SiteDatabase.h"
#include "site/SiteMatcher.h"

namespace dm {

namespace {

enum class RowOutcome : unsigned char { Matched, Skipped, Failed };

// The optimizer's wall-clock limit (60 s by default) would make a slow blow's result depend on the machine and
// its load, and so on the sharding; without it the iteration limits still end every fit.
constexpr double kNoTimeLimit_s = 1e6;

//! A site row: the blow read from its site (read-only: shards on many machines may share the file), matched with
//! its stored markers, conditioning and embedment (else the command's --embedment-m), as `site match` matches it.
//! Adds result and site {site, pile, event, date, blow, record_fingerprint, embedment_m, solution} to \p j: what
//! `merge --site` stores (the solution as a site stores it, without its machine-dependent runtime).
void matchSiteRow(const ManifestRow& row, const MatchRequest& req, nlohmann::json& j) {
  const SiteBlowRef& ref = *row.site;
  const SiteDatabase db = SiteDatabase::openReadOnly(ref.sitePath);
  const std::int64_t blowId = ref.findBlow(db);
  const SiteBlow blow = db.loadBlow(blowId);
  const std::string fingerprint = textFingerprint(db.recordText(blowId));
  ScreenOptions screen;
  screen.conditioning = blow.blow.conditioning();
  screen.finalSet_m = blow.blow.finalSet_m;
  const BlowSignals signals = condition(blow.blow.record, screen.conditioning);
  MatchRequest siteReq = req;
  if (blow.blow.embedment_m) siteReq.embedment_m = blow.blow.embedment_m;
  const MatchReport report = matchBlow(signals, siteReq);
  nlohmann::json result = batchBlowJson(report, blow.blow.record, signals, row.recordPath, req.elements, screen);
  result.erase("runtime_s");
  ProjectBlow holder;
  holder.solutions.push_back(SiteMatcher::solutionOf(report, "batch"));
  holder.solutions.back().runtime_s = 0.0;
  j["result"] = std::move(result);
  j["site"] = {{"site", ref.sitePath},
               {"pile", ref.pile},
               {"event", toString(ref.kind)},
               {"date", ref.dateTime},
               {"blow", ref.blow},
               {"record_fingerprint", fingerprint},
               {"embedment_m", siteReq.embedment_m ? nlohmann::json(*siteReq.embedment_m) : nlohmann::json(nullptr)},
               {"solution", ProjectFile::blowToJson(holder, "", false).at("solutions").at(0)}};
}

}  // namespace

ShardRunner::ShardRunner(const BatchManifest& manifest, ShardRunOptions options)
    : m_manifest(manifest), m_options(std::move(options)) {
  m_options.validate();
  for (const ManifestRow& row : m_manifest.rows()) {
    try {
      row.request(m_options.base).validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(m_manifest.path() + ":" + std::to_string(row.line) + ": row " +
                                  std::to_string(row.index) + ": " + e.what());
    }
    if (m_options.shard.contains(row.index)) m_rows.push_back(&row);
  }
}

ShardRunSummary ShardRunner::run(const RowCallback& onRow) const {
  namespace fs = std::filesystem;
  const fs::path dir(m_options.outDir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw std::runtime_error("cannot create the output folder " + dir.string());

  const int n = static_cast<int>(m_rows.size());
  std::vector<RowOutcome> outcomes(static_cast<std::size_t>(n), RowOutcome::Failed);
  std::mutex callbackMutex;
  parallelFor(n, std::min(m_options.jobs, std::max(n, 1)), [&](int i) {
    const ManifestRow& row = *m_rows[static_cast<std::size_t>(i)];
    const fs::path file = dir / RowResultFile::fileName(row.index);
    std::string status = "matched";
    RowOutcome outcome = RowOutcome::Matched;
    MatchRequest req = row.request(m_options.base);
    req.optimizer.threads = 1;  // one core per row: --jobs decides the parallelism
    req.optimizer.timeLimit_s = kNoTimeLimit_s;
    const std::optional<nlohmann::json> before = m_options.resume ? RowResultFile::read(file) : std::nullopt;
    if (before && RowResultFile::isFinished(*before, row, req)) {
      outcome = RowOutcome::Skipped;
      status = "skipped";
    } else {
      nlohmann::json j = RowResultFile::make(row, req);
      try {
        if (row.site) {
          matchSiteRow(row, req, j);
        } else {
          const Record record = RecordReader().readFile(row.recordPath);
          const BlowSignals blow = condition(record);
          nlohmann::json result = batchBlowJson(matchBlow(blow, req), record, blow, row.recordPath, req.elements);
          result.erase("runtime_s");  // the one field that depends on the machine and its load
          j["result"] = std::move(result);
        }
      } catch (const std::exception& e) {
        // A site row's error names the manifest's line: the site's own message names only the site file.
        const std::string what = row.site ? m_manifest.path() + ":" + std::to_string(row.line) + ": row " +
                                                std::to_string(row.index) + ": '" + row.record + "': " + e.what()
                                          : std::string(e.what());
        j.erase("result");
        j.erase("site");
        j["error"] = what;
        outcome = RowOutcome::Failed;
        status = "failed: " + what;
      }
      writeFileAtomically(file.string(), [&](std::ostream& out) { out << j.dump(2) << "\n"; });
    }
    outcomes[static_cast<std::size_t>(i)] = outcome;
    if (onRow) {
      const std::lock_guard<std::mutex> lock(callbackMutex);
      onRow(row, status);
    }
  });

  ShardRunSummary s;
  s.rows = n;
  for (int i = 0; i < n; ++i) {
    switch (outcomes[static_cast<std::size_t>(i)]) {
      case RowOutcome::Matched:
        ++s.matched;
        break;
      case RowOutcome::Skipped:
        ++s.skipped;
        break;
      case RowOutcome::Failed:
        s.failedRows.push_back(m_rows[static_cast<std::size_t>(i)]->index);
        break;
    }
  }
  return s;
}

}  // namespace dm
