// One forward run of the doctor's model (characteristics, 48 cells over L/c, N = 10) with and without a model
// effect: the effects put ExtendedSoilLaw on every soil node, which the solver takes node by node (issue #19).
// Run: dm_bench --benchmark_filter=EffectForward

#include <benchmark/benchmark.h>

#include <string>

#include "diagnose/EffectExtension.h"
#include "match/ForwardModel.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

void BM_EffectForward(benchmark::State& state) {
  const dm::BlowSignals blow =
      dm::condition(dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/data/doctor/drop_conc20.csv"));
  dm::ForwardModelParams fp;
  fp.cellTime_s = dm::characteristicsCellTime(blow, 48.0);
  const dm::ForwardModel model(blow, fp);
  const int n = fp.elements;
  dm::SoilParameters soil = dm::SoilParameters::zeros(n);
  // A plausible soil: 80 % of the peak force as capacity, a third of it at the toe, damping 0.4 Z in all.
  for (int e = 1; e < n; ++e) {
    soil.ultimate_N(e) = 0.8 * model.maxMeasuredForce() * (e == n - 1 ? 1.0 / 3.0 : 2.0 / 3.0 / (n - 2));
    soil.quake_m(e) = 2.5e-3;
    soil.damping_Nspm(e) = 0.4 * blow.impedance_Nspm / (n - 1);
  }
  dm::ModelEffects effects;
  if (state.range(0) == 1) effects.add({dm::EffectKind::DampingDrop, {0.5}});
  if (state.range(0) == 2) effects.add({dm::EffectKind::Hardening, {0.1}});
  if (state.range(0) == 3) effects.add({dm::EffectKind::ToeGap, {2e-3}});
  for (auto _ : state) benchmark::DoNotOptimize(dm::EffectExtension::simulateForce(model, soil, effects));
}

BENCHMARK(BM_EffectForward)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace
