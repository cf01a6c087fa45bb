// deltamatch-cli batch RECORD... [--jobs K] [--method auto|thesis] [--elements N] [--pile-model M] [--lumped-masses M]
// [--embedment-m E | --embedment-ft E] --json OUT
//
// Blows are matched in the order given, each starting from the previous blow's solution. With --jobs K
// the list is cut into K contiguous runs matched in parallel (one core each); the first blow of every
// run starts from the thesis routine, the others from their predecessor. A blow of a different pile
// (length or impedance) than its predecessor starts afresh: another pile's solution is no warm start.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "CliCommands.h"
#include "PileModelOptions.h"
#include "common/ParallelFor.h"
#include "match/BlowMatcher.h"
#include "match/MatchReportJson.h"
#include "match/WarmStart.h"
#include "quality/MatchDataQuality.h"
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

}  // namespace

void registerBatch(CLI::App& app) {
  auto* cmd = app.add_subcommand("batch", "Match blows one after another, each from the previous solution");
  auto records = std::make_shared<std::vector<std::string>>();
  auto jobs = std::make_shared<int>(1);
  auto method = std::make_shared<std::string>("auto");
  auto elements = std::make_shared<int>(10);
  auto json = std::make_shared<std::string>();
  auto pileModel = std::make_shared<std::string>("characteristics");
  auto pileOptions = std::make_shared<PileModelOptions>();
  cmd->add_option("RECORD", *records, "deltamatch-record CSV files, in blow order")->required();
  cmd->add_option("--jobs", *jobs, "parallel runs (default 1)")->check(CLI::Range(1, 64));
  cmd->add_option("--method", *method, "auto (default) or thesis")->check(CLI::IsMember({"auto", "thesis"}));
  cmd->add_option("--elements", *elements, "number of soil elements N (default 10)")->check(CLI::Range(3, 200));
  cmd->add_option("--json", *json, "output JSON")->required();
  cmd->add_option("--pile-model", *pileModel, "characteristics (default: no numerical dispersion) or lumped (App. A1)")
      ->check(CLI::IsMember({"characteristics", "lumped"}));
  pileOptions->addTo(cmd);
  cmd->callback([=] {
    MatchRequest base;  // every blow's request, checked here: bad options stop the batch before any work
    base.method = parseMatchMethod(*method);
    base.elements = *elements;
    base.pileModel = parsePileModelKind(*pileModel);
    pileOptions->applyTo(base);
    // Read and condition everything first: a bad file stops the batch before any work (exit 2).
    std::vector<BlowInput> inputs;
    for (const std::string& p : *records) {
      BlowInput in{p, RecordReader().readFile(p), {}};
      in.blow = condition(in.record);
      inputs.push_back(std::move(in));
    }
    const int n = static_cast<int>(inputs.size());
    const int k = std::min(*jobs, n);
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
    out["method"] = *method;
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
        j = matchReportToJson(reports[static_cast<std::size_t>(i)], in.blow);
        const MatchDataQuality dq =
            MatchDataQuality::assess(in.record, in.blow, reports[static_cast<std::size_t>(i)].solution, *elements);
        j["data_quality"] = dq.toJson();
        j["warnings"] = dq.warnings;
        j["record"] = in.path;
        j["name"] = in.record.name;
        j["blow"] = in.record.blow;
        const Solution& s = reports[static_cast<std::size_t>(i)].solution;
        summary.push_back({{"blow", in.record.blow},
                           {"record", in.path},
                           {"capacity_N", s.capacity()},
                           {"capacity_range_N", {s.capacityRange_N[0], s.capacityRange_N[1]}},
                           {"max_damping_N", s.maxDamping_N},
                           {"match_quality", s.quality.quality}});
      }
      blows.push_back(j);
    }
    out["blows"] = blows;
    out["capacity_by_blow"] = summary;
    writeFileAtomically(*json, out.dump(2) + "\n");
    std::cout << "matched " << (n - failed) << " of " << n << " blows; wrote " << *json << "\n";
    if (failed > 0) throw InputError(std::to_string(failed) + " blow(s) could not be matched (see the JSON)");
  });
}

}  // namespace dm::cli
