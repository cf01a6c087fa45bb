#include "batch/ShardRunner.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "batch/BatchBlowJson.h"
#include "batch/RowResultFile.h"
#include "common/AtomicFile.h"
#include "common/ParallelFor.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace dm {

namespace {

enum class RowOutcome : unsigned char { Matched, Skipped, Failed };

// The optimizer's wall-clock limit (60 s by default) would make a slow blow's result depend on the machine and
// its load, and so on the sharding; without it the iteration limits still end every fit.
constexpr double kNoTimeLimit_s = 1e6;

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
        const Record record = RecordReader().readFile(row.recordPath);
        const BlowSignals blow = condition(record);
        nlohmann::json result = batchBlowJson(matchBlow(blow, req), record, blow, row.recordPath, req.elements);
        result.erase("runtime_s");  // the one field that depends on the machine and its load
        j["result"] = std::move(result);
      } catch (const std::exception& e) {
        j["error"] = e.what();
        outcome = RowOutcome::Failed;
        status = std::string("failed: ") + e.what();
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
