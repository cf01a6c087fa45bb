// Google Benchmark for the cluster-ready batch (issue #19): generated blows matched with auto, N = 10, through
// the manifest batch (ShardRunner: read, condition, match, one atomic result file per blow), once on one job
// and once on --jobs 2. Target: the 2-job run takes at most 0.55 x (blows x the single-blow time measured in the
// same run), i.e. at least 1.8x the throughput of one job. The argument is the number of blows: 1000 is the
// issue's case (about 15 minutes of one core per pass); 16 runs here in a minute.
//   dm_bench --benchmark_filter=BM_ManifestBatch/16

#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "batch/BatchManifest.h"
#include "batch/ShardRunner.h"
#include "record/RecordWriter.h"
#include "synth/RecordGenerator.h"
#include "synth/RecoverySet.h"
#include "synth/SynthModel.h"

namespace {

namespace fs = std::filesystem;

// Writes \p count seeded blows of the recovery set and their manifest into \p dir; returns the manifest path.
// The generator's lumped pile with its fewest elements (60): quick to generate, and another model than the
// matcher's default (characteristics).
fs::path writeBlows(const fs::path& dir, int count) {
  fs::create_directories(dir);
  dm::RecoverySetParams p;
  p.seed = 19;
  p.count = count;
  p.elements = 60;
  p.pileModel = dm::PileModelKind::Lumped;
  const fs::path manifest = dir / "manifest.csv";
  std::ofstream out(manifest);
  out << "record\n";
  int i = 0;
  for (const nlohmann::json& model : dm::recoverySetModels(p)) {
    const std::string name = "blow" + std::to_string(i++) + ".csv";
    dm::RecordWriter().writeFile(dm::RecordGenerator(dm::SynthModel::fromJson(model)).generate().record,
                                 (dir / name).string());
    out << name << "\n";
  }
  return manifest;
}

// CPU time of the whole process (every thread), s.
double processCpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct RunTime {
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

RunTime runShard(const dm::BatchManifest& manifest, const fs::path& out, int jobs) {
  fs::remove_all(out);
  dm::ShardRunOptions options;
  options.outDir = out.string();
  options.jobs = jobs;
  options.base.method = dm::MatchMethod::Auto;
  options.base.elements = 10;
  const dm::ShardRunner runner(manifest, options);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = processCpu_s();
  const dm::ShardRunSummary s = runner.run();
  const RunTime t{std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), processCpu_s() - c0};
  if (!s.failedRows.empty()) throw std::runtime_error("a generated blow could not be matched");
  return t;
}

void BM_ManifestBatch(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const fs::path dir = fs::temp_directory_path() / ("dm_batch_bench_" + std::to_string(count));
  const dm::BatchManifest manifest = dm::BatchManifest::read(writeBlows(dir, count).string());
  RunTime single, two;
  for (auto _ : state) {
    single = runShard(manifest, dir / "one", 1);
    two = runShard(manifest, dir / "two", 2);
    state.SetIterationTime(two.wall_s);
  }
  // The single-blow time: the mean over the same blows on one job (blows differ; one of them would not do).
  const double singleBlow = single.wall_s / count;
  state.counters["single_blow_s"] = singleBlow;
  state.counters["jobs1_s"] = single.wall_s;
  state.counters["jobs2_s"] = two.wall_s;
  // The criterion: at most 0.55.
  state.counters["ratio_to_blows_x_single"] = two.wall_s / (count * singleBlow);
  // Cores the 2-job run actually got (CPU / wall, ideally 2): on a shared machine below 2 the ratio says more
  // about the load than about the batch.
  state.counters["jobs2_cores_used"] = two.cpu_s / two.wall_s;
  fs::remove_all(dir);
}
BENCHMARK(BM_ManifestBatch)->Arg(16)->Arg(64)->Arg(1000)->Unit(benchmark::kSecond)->Iterations(1)->UseManualTime();

}  // namespace
