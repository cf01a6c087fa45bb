// Google Benchmark: one forward run of the characteristics pile model over 8L/c, in ns per node-step,
// beside a minimal elastic loop on the same mesh with no soil, timed in the same binary (the issue's
// reference: target <= 3x that loop). The soil is the lumped benchmark's (SolverBench.cpp), spread onto
// the nodes: 60 % skin on every node, 40 % toe, quake 2.5 mm, skin damping 0.1 Z in total, toe 0.4 Z.
// Run: dm_bench --benchmark_filter='Characteristics|ElasticLoop' --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
//
// Measured (median of 5, CPU time, Release, GCC 12.2, Debian 12, 2-core AMD EPYC VM at 2.1 GHz shared with
// other jobs, load average about 3 before and 7 after; both loops in this binary), ns per node-step:
//                      cells 40   cells 160
//   before (c2599d9)     9.82       8.21      (elastic loop 0.77 / 0.70: 12.8x / 11.7x)
//   skin arrays          3.62       1.94      (elastic loop 0.76 / 0.69:  4.8x /  2.8x)
// 2026-12-17 (b2dbb7f+, median of 5, load average 2-3), ns per node-step, forward / elastic loop:
//                      cells 40     cells 48     cells 96     cells 160
//   input 140 kHz      3.48/1.10    2.97/0.77    2.33/0.90    2.33/0.86   (noisy: a build ran beside it)
//   input  20 kHz      2.85/0.77    2.59/0.74    2.06/0.70    1.99/0.77   (3.7x, 3.5x, 2.9x, 2.6x)
// At matching's 96 cells and above the target holds on a record-rate input; at 40 and 48 cells (the
// doctor's grid) the per-step and per-sample costs kept it at 3.5-3.7x.
// 2026-12-17 (74a483a+: the skin loop also for AVX-512, the input slopes once per run; quiet machine, load
// below 1, median of 7; three more runs of 9 at 48 cells / 20 kHz: 2.83x, 2.88x, 2.86x), forward / elastic:
//                      cells 40     cells 48     cells 96     cells 160
//   input 140 kHz      3.33/0.78    2.75/0.77    1.60/0.70    1.24/0.67   (4.3x, 3.6x, 2.3x, 1.8x)
//   input  20 kHz      2.43/0.71    2.21/0.71    1.48/0.68    1.23/0.69   (3.4x, 3.1x, 2.2x, 1.8x)
// The target holds at the doctor's 48 cells and above on a record-rate input; a 140 kHz input (10 samples
// per step, each integrated exactly) and the 40-cell grid, which no workflow uses, stay above it.
// With 160 cells the forward run is within the 3x target (2.6x to 3.1x over several loaded runs); with 40 the
// per-run and per-step costs that the elastic loop leaves out (input checks, the exact input integral over
// the 4000 samples, the top and toe nodes on the per-node path) dominate and it is about 4.7x. The solver's
// skin loop runs its AVX2 build where the processor has one (runtime dispatch, same roundings); the elastic
// loop is built for the baseline x86-64 (SSE2) like the rest of this binary.

#include <benchmark/benchmark.h>

#include <cmath>

#include "pile/CharacteristicsMesh.h"
#include "soil/SoilModel.h"
#include "solver/CharacteristicsSolver.h"
#include "units/Units.h"

namespace {

dm::PileModel f60() {
  const double E = 30.0e6 * dm::units::psi;
  const double c = 17000.0 * dm::units::ft;
  return dm::PileModel::uniform(60.5 * dm::units::ft, 9.82 * dm::units::in2, E, E / (c * c));
}

struct Input {
  Eigen::VectorXd t, a;
};

//! The input over 8L/c sampled at \p rate_Hz (the per-sample work of the exact input integral and of the
//! input check grows with it; the bundled records are sampled at 20 kHz).
Input pulse(double lc, double rate_Hz) {
  const double V = 9.1 * dm::units::ft;
  const double tau = 1.64e-3;
  const int m = static_cast<int>(std::lround(8.0 * lc * rate_Hz));
  Input in{Eigen::VectorXd::LinSpaced(m, 0.0, 8.0 * lc), Eigen::VectorXd(m)};
  for (int i = 0; i < m; ++i) {
    const double s = in.t(i) / tau;
    in.a(i) = V / tau * std::exp(2.0 * (1.0 - s)) * (2.0 * s - 2.0 * s * s);
  }
  return in;
}

void counters(benchmark::State& state, int nodes, int steps) {
  state.counters["ns_per_node_step"] =
      benchmark::Counter(static_cast<double>(nodes) * steps * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["nodes"] = nodes;
  state.counters["steps"] = steps;
}

//! The characteristics solver with the standard soil on every node (range(0) cells over L).
void BM_CharacteristicsForward(benchmark::State& state) {
  const dm::PileModel pile = f60();
  const double lc = pile.travelTime();
  const dm::CharacteristicsMesh mesh = dm::CharacteristicsMesh::build(pile, lc / static_cast<double>(state.range(0)));
  const int n = mesh.nodes();
  const double Z = pile.impedanceAtTop();
  dm::SoilParameters sp = dm::SoilParameters::zeros(n);
  for (int i = 1; i + 1 < n; ++i) {
    sp.ultimate_N(i) = 0.6e6 / (n - 2);
    sp.quake_m(i) = 2.5e-3;
    sp.damping_Nspm(i) = 0.1 * Z / (n - 2);
  }
  sp.ultimate_N(n - 1) = 0.4e6;
  sp.quake_m(n - 1) = 2.5e-3;
  sp.damping_Nspm(n - 1) = 0.4 * Z;
  const dm::SoilModel soil = dm::SoilModel::fromParameters(sp);
  dm::SolverParams params;
  params.duration_s = 8.0 * lc;
  params.storeHistories = false;
  const dm::CharacteristicsSolver solver(mesh, params);
  const Input in = pulse(lc, 1e3 * static_cast<double>(state.range(1)));
  dm::SolverResult r;
  for (auto _ : state) {
    solver.run(in.t, in.a, soil, r);
    benchmark::DoNotOptimize(r.topForce.data());
  }
  counters(state, n, r.steps());
}

//! The least a characteristics step can cost: the same mesh, the same input and steps, waves through
//! every node with the impedance-step update and no soil, written inline.
void BM_ElasticLoopReference(benchmark::State& state) {
  const dm::PileModel pile = f60();
  const double lc = pile.travelTime();
  const dm::CharacteristicsMesh mesh = dm::CharacteristicsMesh::build(pile, lc / static_cast<double>(state.range(0)));
  const int cells = mesh.cells();
  const double dt = mesh.dt;
  const int steps = static_cast<int>(std::floor(8.0 * lc / dt + 1e-9)) + 1;
  const Input in = pulse(lc, 1e3 * static_cast<double>(state.range(1)));
  const Eigen::VectorXd& Z = mesh.cellImpedance;
  Eigen::VectorXd down(cells), up(cells), downNew(cells), upNew(cells), v(cells + 1), force(steps);
  for (auto _ : state) {
    down.setZero();
    up.setZero();
    double vTop = 0.0, aPrev = in.a(0);
    Eigen::Index k = 0;
    for (int j = 1; j < steps; ++j) {
      const double tj = j * dt;
      while (k + 1 < in.t.size() && in.t(k + 1) <= tj) ++k;
      const double w = (tj - in.t(k)) / (in.t(k + 1) - in.t(k));
      const double a = in.a(k) + w * (in.a(k + 1) - in.a(k));
      vTop += 0.5 * dt * (aPrev + a);
      aPrev = a;
      v(0) = vTop;
      force(j) = 2.0 * up(0) + Z(0) * vTop;
      downNew(0) = force(j) - up(0);
      for (int i = 1; i <= cells; ++i) {
        const double wd = down(i - 1);
        const double wu = i < cells ? up(i) : 0.0;
        const double zb = i < cells ? Z(i) : 0.0;
        v(i) = 2.0 * (wd - wu) / (Z(i - 1) + zb);
        upNew(i - 1) = wd - Z(i - 1) * v(i);
        if (i < cells) downNew(i) = wu + zb * v(i);
      }
      down.swap(downNew);
      up.swap(upNew);
    }
    benchmark::DoNotOptimize(force.data());
  }
  counters(state, cells + 1, steps);
}

}  // namespace

// Arguments: cells over L/c, input sampling rate in kHz (140: 4000 samples over 8L/c, as measured before;
// 20: the bundled records' rate).
BENCHMARK(BM_CharacteristicsForward)
    ->ArgsProduct({{40, 48, 96, 160}, {140, 20}})
    ->ArgNames({"cells", "kHz"})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ElasticLoopReference)
    ->ArgsProduct({{40, 48, 96, 160}, {140, 20}})
    ->ArgNames({"cells", "kHz"})
    ->Unit(benchmark::kMicrosecond);
