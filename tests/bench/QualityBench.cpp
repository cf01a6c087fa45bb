// Issue #15 target: the data-quality screening of one blow (what `deltamatch-cli check` does after
// reading and conditioning the record) in <= 5 ms; the PDA quantities alongside.
// Run: dm_bench --benchmark_filter=Quality --benchmark_repetitions=3

#include <benchmark/benchmark.h>

#include <string>

#include "quality/ChannelSignals.h"
#include "quality/PdaQuantities.h"
#include "quality/QualityScreen.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

void BM_QualityCheckOneBlow(benchmark::State& state, const std::string& file) {
  const dm::Record rec = dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/" + file);
  const dm::BlowSignals blow = dm::condition(rec);
  const dm::QualityScreen screen;
  for (auto _ : state) {
    const dm::QualityReport r = screen.screen(rec, blow);
    benchmark::DoNotOptimize(r.overall());
  }
}

void BM_QualityCheckAndQuantitiesOneBlow(benchmark::State& state, const std::string& file) {
  const dm::Record rec = dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/" + file);
  const dm::BlowSignals blow = dm::condition(rec);
  const dm::QualityScreen screen;
  for (auto _ : state) {
    const dm::QualityReport r = screen.screen(rec, blow);
    const dm::ChannelSignals ch = dm::ChannelSignals::of(rec, blow);
    const dm::PdaQuantities q = dm::PdaQuantities::compute(blow, &ch);
    benchmark::DoNotOptimize(r.overall());
    benchmark::DoNotOptimize(q.emx_J);
  }
}

BENCHMARK_CAPTURE(BM_QualityCheckOneBlow, clipping_steel18, std::string("data/faults/clipping_steel18.csv"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_QualityCheckOneBlow, clean_conc24, std::string("data/faults/clean_conc24.csv"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_QualityCheckAndQuantitiesOneBlow, clipping_steel18,
                  std::string("data/faults/clipping_steel18.csv"))
    ->Unit(benchmark::kMillisecond);

}  // namespace
