// Issue #6 target: diagnose one blow with N = 10 in <= 10 s on the 2-core machine. Issue #19: at least 3x faster
// than at commit 34d4395, both binaries side by side on the same machine (each reads its own data/doctor/).
// Run: dm_bench --benchmark_filter=Diagnose --benchmark_repetitions=3

#include <benchmark/benchmark.h>

#include <string>

#include "diagnose/Diagnoser.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

void BM_DiagnoseOneBlowN10(benchmark::State& state, const std::string& file) {
  const dm::BlowSignals blow = dm::condition(dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/" + file));
  for (auto _ : state) {
    const dm::Diagnosis d = dm::diagnose(blow);
    benchmark::DoNotOptimize(d.finalQuality());
  }
}

BENCHMARK_CAPTURE(BM_DiagnoseOneBlowN10, lag_steel18, std::string("data/doctor/lag_steel18.csv"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_DiagnoseOneBlowN10, drop_conc20, std::string("data/doctor/drop_conc20.csv"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_DiagnoseOneBlowN10, none_steel18, std::string("data/doctor/none_steel18.csv"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
