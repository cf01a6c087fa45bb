// Google Benchmark for the "fit by inspection" edit path (issue 4 §5): one edit re-run = new S0 ->
// lumped-mass analysis -> computed top force -> match quality and per-element damping maxima, without
// painting. Targets: <= 30 ms for N = 10 and <= 100 ms for N = 40.

#include <benchmark/benchmark.h>

#include <string>

#include "match/InspectionModel.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

dm::BlowSignals loadToledo() {
  return dm::condition(dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/data/toledo_slow_rise.csv"));
}

//! A plausible trial soil: uniform skin, a toe twice one skin element, quake 2.5 mm, d = 0.2 EA/c spread.
dm::SoilParameters startSoil(const dm::BlowSignals& blow, int n) {
  dm::SoilParameters s = dm::SoilParameters::zeros(n);
  s.ultimate_N.setConstant(200e3 / (n + 1));
  s.ultimate_N(n - 1) *= 2.0;
  s.ultimate_N(0) = 0.0;
  s.quake_m.setConstant(2.5e-3);
  s.damping_Nspm.setConstant(0.2 * blow.impedance_Nspm / n);
  return s;
}

void BM_EditRerun(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const dm::BlowSignals blow = loadToledo();
  dm::InspectionModelParams params;
  params.forward.elements = n;
  dm::InspectionModel model(blow, startSoil(blow, n), blow.precompression_N, params);
  dm::SoilParameters soil = model.soil();
  const int e = n - 2;  // the lowest skin element, as in data set 12
  const double s0 = soil.ultimate_N(e);
  bool lower = true;
  for (auto _ : state) {
    soil.ultimate_N(e) = lower ? s0 - 35e3 * s0 / (s0 + 35e3) : s0;  // alternate, so every run differs
    lower = !lower;
    model.setSoil(soil);
    benchmark::DoNotOptimize(model.quality().quality);
    benchmark::DoNotOptimize(model.computedForce().data());
  }
  state.counters["pile_points"] = static_cast<double>(model.forward().meshPoints());
  state.counters["steps"] = static_cast<double>(model.result().steps());
}
BENCHMARK(BM_EditRerun)->Arg(10)->Arg(40)->Unit(benchmark::kMillisecond);

}  // namespace
