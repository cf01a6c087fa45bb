// deltamatch-cli batch RECORD... [--jobs K] [--method auto|thesis] [--elements N] [--pile-model M] [--lumped-masses M]
// [--embedment-m E | --embedment-ft E] --json OUT
// deltamatch-cli batch --manifest FILE.csv [--shard I/N] --out DIR [--resume] [--jobs K] [the same match options]
//
// Blows are matched in the order given, each starting from the previous blow's solution. With --jobs K
// the list is cut into K contiguous runs matched in parallel (one core each); the first blow of every
// run starts from the thesis routine, the others from their predecessor. A blow of a different pile
// (length or impedance) than its predecessor starts afresh: another pile's solution is no warm start.
//
// With --manifest (issue #19, cluster-ready batch) every blow starts afresh from the thesis routine, so that
// its result does not depend on the sharding; the rules are in core/batch (BatchManifest, ShardRunner).

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "CliCommands.h"
#include "PileModelOptions.h"
#include "batch/BatchBlowJson.h"
#include "batch/BatchManifest.h"
#include "batch/ShardRunner.h"
#include "common/ParallelFor.h"
#include "match/BlowMatcher.h"
#include "match/WarmStart.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace dm::cli {

namespace {

struct BlowInput {
  std::string path;
  Record record;
  BlowSignals blow;
};

class ProgressBar {
 public:
  explicit ProgressBar(int total) : m_total(total) { draw(""); }
  void step(const std::string& label) {
    std::lock_guard<std::mutex> lock(m_mutex);
    ++m_done;
    draw(label);
    if (m_done == m_total) std::fputc('\n', stderr);
  }

 private:
  void draw(const std::string& label) {
    const int width = 30;
    const int filled = m_total > 0 ? width * m_done / m_total : width;
    std::fprintf(stderr, "\r[%s%s] %d/%d %s", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), m_done, m_total, label.c_str());
    std::fflush(stderr);
  }
  int m_total;
  int m_done = 0;
  std::mutex m_mutex;
};

struct BatchArgs {
  std::vector<std::string> records;
  int jobs = 1;
  std::string method = "auto";
  int elements = 10;
  std::string json;
  std::string pileModel = "characteristics";
  std::string manifest;
  std::string shard = "0/1";
  std::string out;
  bool resume = false;
};

// The positional form: blows in order, warm-started from their predecessor within each run of --jobs.
void runRecordList(const BatchArgs& a, const MatchRequest& base) {
  // Read and condition everything first: a bad file stops the batch before any work (exit 2).
  std::vector<BlowInput> inputs;
  for (const std::string& p : a.records) {
    BlowInput in{p, RecordReader().readFile(p), {}};
    in.blow = condition(in.record);
    inputs.push_back(std::move(in));
  }
  const int n = static_cast<int>(inputs.size());
  const int k = std::min(a.jobs, n);
  std::vector<MatchReport> reports(static_cast<std::size_t>(n));
  std::vector<std::string> errors(static_cast<std::size_t>(n));
  ProgressBar bar(n);
  auto runChunk = [&](int begin, int end) {
    std::optional<SoilParameters> previous;
    for (int i = begin; i < end; ++i) {
      MatchRequest req = base;
      req.optimizer.threads = 1;  // one core per run: --jobs decides the parallelism
      if (i > begin)
        req.start = warmStart(inputs[static_cast<std::size_t>(i - 1)].blow.pile, previous,
                              inputs[static_cast<std::size_t>(i)].blow.pile, req.elements);
      try {
        reports[static_cast<std::size_t>(i)] = matchBlow(inputs[static_cast<std::size_t>(i)].blow, req);
        previous = reports[static_cast<std::size_t>(i)].solution.soil;
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(i)] = e.what();
        previous.reset();
      }
      bar.step(inputs[static_cast<std::size_t>(i)].record.blow);
    }
  };
  // One chunk of consecutive blows per job (the warm start runs within a chunk).
  parallelFor(k, k, [&](int c) { runChunk(c * n / k, (c + 1) * n / k); });

  nlohmann::json out;
  out["jobs"] = k;
  out["method"] = a.method;
  nlohmann::json blows = nlohmann::json::array();
  nlohmann::json summary = nlohmann::json::array();
  int failed = 0;
  for (int i = 0; i < n; ++i) {
    const BlowInput& in = inputs[static_cast<std::size_t>(i)];
    nlohmann::json j;
    if (!errors[static_cast<std::size_t>(i)].empty()) {
      j["record"] = in.path;
      j["error"] = errors[static_cast<std::size_t>(i)];
      ++failed;
    } else {
      j = batchBlowJson(reports[static_cast<std::size_t>(i)], in.record, in.blow, in.path, a.elements);
      summary.push_back(capacitySummaryJson(j));
    }
    blows.push_back(j);
  }
  out["blows"] = blows;
  out["capacity_by_blow"] = summary;
  writeFileAtomically(a.json, out.dump(2) + "\n");
  std::cout << "matched " << (n - failed) << " of " << n << " blows; wrote " << a.json << "\n";
  if (failed > 0) throw InputError(std::to_string(failed) + " blow(s) could not be matched (see the JSON)");
}

// The manifest form: this process's shard, one result file per row (core/batch/ShardRunner).
void runManifest(const BatchArgs& a, const MatchRequest& base) {
  const BatchManifest manifest = BatchManifest::read(a.manifest);
  ShardRunOptions options;
  options.shard = ShardSpec::parse(a.shard);
  options.outDir = a.out;
  options.resume = a.resume;
  options.jobs = a.jobs;
  options.base = base;
  const ShardRunner runner(manifest, options);
  std::optional<ProgressBar> bar;
  if (!runner.rows().empty()) bar.emplace(static_cast<int>(runner.rows().size()));
  ShardRunSummary s;
  try {
    s = runner.run([&](const ManifestRow& row, const std::string& status) {
      bar->step("row " + std::to_string(row.index) + " " + status);
    });
  } catch (const std::runtime_error& e) {
    // Rows that cannot be matched are in their files; what escapes is the folder or a file not writable.
    throw InputError("cannot write the results in " + a.out + ": " + e.what());
  }
  std::cout << "shard " << a.shard << ": " << s.rows << " of " << manifest.rows().size() << " rows; matched "
            << s.matched << ", skipped " << s.skipped << " (finished before), failed " << s.failedRows.size()
            << "; results in " << a.out << "\n";
  if (!s.failedRows.empty()) {
    std::string list;
    for (const int r : s.failedRows) list += (list.empty() ? "" : ", ") + std::to_string(r);
    throw InputError("row(s) " + list + " could not be matched (see their row files in " + a.out + ")");
  }
}

}  // namespace

void registerBatch(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "batch",
      "Match blows one after another, each from the previous solution; or, with --manifest, one shard of a "
      "manifest, every blow from its own thesis-routine start (no warm start: the result does not depend on "
      "the sharding)");
  auto a = std::make_shared<BatchArgs>();
  auto pileOptions = std::make_shared<PileModelOptions>();
  auto* records = cmd->add_option("RECORD", a->records, "deltamatch-record CSV files, in blow order");
  cmd->add_option("--jobs", a->jobs, "parallel runs (default 1)")->check(CLI::Range(1, 64));
  cmd->add_option("--method", a->method, "auto (default) or thesis (manifest: where a row gives none)")
      ->check(CLI::IsMember({"auto", "thesis"}));
  cmd->add_option("--elements", a->elements, "number of soil elements N (default 10; manifest: where a row gives none)")
      ->check(CLI::Range(3, 200));
  auto* json = cmd->add_option("--json", a->json, "output JSON (RECORD form)");
  auto* manifest = cmd->add_option("--manifest", a->manifest,
                                   "CSV manifest: header with record (path relative to the manifest's folder, or "
                                   "site:FILE.dmsite#PILE/EVENT[@DATE]/BLOW, a blow of a site read read-only) and "
                                   "optional method and elements, one row per blow");
  cmd->add_option("--shard", a->shard, "with --manifest: run shard I of N (0-based), the rows with index % N == I")
      ->needs(manifest);
  cmd->add_option("--out", a->out, "with --manifest: folder for the per-row results (row-NNNNNN.json)")
      ->needs(manifest);
  cmd->add_flag("--resume", a->resume, "with --manifest: skip rows whose result file holds a finished result")
      ->needs(manifest);
  manifest->excludes(records)->excludes(json);
  cmd->add_option("--pile-model", a->pileModel,
                  "characteristics (default: no numerical dispersion) or lumped (App. A1)")
      ->check(CLI::IsMember({"characteristics", "lumped"}));
  pileOptions->addTo(cmd);
  cmd->callback([a, pileOptions] {
    MatchRequest base;  // every blow's request, checked here: bad options stop the batch before any work
    base.method = parseMatchMethod(a->method);
    base.elements = a->elements;
    base.pileModel = parsePileModelKind(a->pileModel);
    pileOptions->applyTo(base);
    if (!a->manifest.empty()) {
      if (a->out.empty()) throw InputError("batch --manifest needs --out DIR");
      runManifest(*a, base);
      return;
    }
    if (a->records.empty() || a->json.empty())
      throw InputError("batch needs RECORD... --json OUT, or --manifest FILE.csv --shard I/N --out DIR");
    runRecordList(*a, base);
  });
}

}  // namespace dm::cli
