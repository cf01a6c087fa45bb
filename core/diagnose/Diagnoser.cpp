#include "diagnose/Diagnoser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/ParallelFor.h"
#include "diagnose/EffectExtension.h"
#include "match/Optimizer.h"
#include "match/ThesisRoutine.h"
#include "record/Conditioning.h"
#include "units/Units.h"

namespace dm {

void DiagnoseParams::validate() const {
  if (elements < 3 || elements > 100) throw std::invalid_argument("diagnose: elements must be in [3, 100]");
  if (pileMasses < 10 || pileMasses > 400) throw std::invalid_argument("diagnose: pileMasses must be in [10, 400]");
  if (maxRounds < 1 || maxRounds > 5) throw std::invalid_argument("diagnose: maxRounds must be in [1, 5]");
  if (!std::isfinite(minScore)) throw std::invalid_argument("diagnose: minScore must be finite");
  if (!(minImprovement >= 0.0) || minImprovement >= 1.0)
    throw std::invalid_argument("diagnose: minImprovement must be in [0, 1)");
  if (fitIterations < 1 || fitIterations > 500)
    throw std::invalid_argument("diagnose: fitIterations must be in [1, 500]");
  if (scanPoints < 2 || scanPoints > 20) throw std::invalid_argument("diagnose: scanPoints must be in [2, 20]");
  if (starts < 1 || starts > 10) throw std::invalid_argument("diagnose: starts must be in [1, 10]");
  if (finalIterations < 1 || finalIterations > 500)
    throw std::invalid_argument("diagnose: finalIterations must be in [1, 500]");
  if (finalRestarts < 0 || finalRestarts > 20)
    throw std::invalid_argument("diagnose: finalRestarts must be in [0, 20]");
  if (startIterations < 1 || startIterations > 100)
    throw std::invalid_argument("diagnose: startIterations must be in [1, 100]");
  if (threads < 0 || threads > 64) throw std::invalid_argument("diagnose: threads must be in [0, 64]");
  if (!(zeroLineSigmas >= 0.0) || zeroLineSigmas > 10.0)
    throw std::invalid_argument("diagnose: zeroLineSigmas must be in [0, 10]");
  windows.validate();
}

namespace {

double rss(const Eigen::VectorXd& measured, const Eigen::VectorXd& computed) {
  return (measured - computed).squaredNorm();
}

// Standard error of the conditioning's motion baseline (the mean acceleration before t_i - guard, App. B),
// m/s^2: the noise sd from first differences (as the conditioning's, blind to a slow trend) over the root of
// the sample count. 0 when fewer than 10 samples precede the guard.
double zeroLineError(const BlowSignals& blow) {
  const double guard = ConditioningParams{}.baselineGuard_s;
  Eigen::Index n = 0;
  while (n < blow.t.size() && blow.t(n) < -guard) ++n;
  if (n < 10) return 0.0;
  const Eigen::VectorXd a = blow.acceleration.head(n);
  const double sd = std::sqrt((a.tail(n - 1) - a.head(n - 1)).squaredNorm() / (2.0 * static_cast<double>(n - 1)));
  return sd / std::sqrt(static_cast<double>(n));
}

struct Fit {
  Solution solution;
  ModelEffects effects;
  Eigen::VectorXd force;
  double rss = 0.0;
};

// Refits soil and the effects \p kinds from \p soil and the values \p start (one per kind, in order);
// \p zeroLineBound_mps2 > 0 fits the accelerometer zero-line offset within +- that bound as well.
Fit refit(const ForwardModel& model, const std::vector<EffectKind>& kinds, const SoilParameters& soil,
          const ModelEffects& start, int iterations, const Progress* progress, int restarts = 0,
          double zeroLineBound_mps2 = 0.0) {
  const EffectExtension ext(model, kinds, {}, zeroLineBound_mps2);
  OptimizerParams op;
  op.maxIterations = iterations;
  op.restarts = restarts;
  op.computeRanges = false;
  op.threads = 1;  // the candidates run in parallel instead
  Optimizer opt(model, op, &ext);
  Progress cancelOnly;
  if (progress) cancelOnly.isCancelled = progress->isCancelled;
  const OptimizerResult r = opt.run(soil, ext.unknowns(start), &cancelOnly);
  Fit f;
  f.solution = r.solution;
  f.effects = ext.effects(r.extension);
  f.force = ext.simulateForce(r.solution.soil, r.extension);
  f.rss = rss(model.measuredForce(), f.force);
  return f;
}

// Start values of the new effect: the neutral point and a grid over its bounds, ranked by the misfit with
// the current soil; for impedance_change also the depths where the base model disagrees before 2L/c
// (a section change reflects at 2x/c, which the base model can only partly absorb with soil).
std::vector<ModelEffect> scanStarts(const ForwardModel& model, const SoilParameters& soil, const ModelEffects& current,
                                    EffectKind kind, int points, const std::vector<DisagreementWindow>& windows,
                                    int keep) {
  const EffectInfo& info = effectInfo(kind);
  Eigen::VectorXd lo, hi;
  const double L = model.blow().pile.length();
  info.bounds(L, lo, hi);
  const auto p = static_cast<int>(info.parameters.size());
  if (p == 0) return {ModelEffect{kind, {}}};
  std::vector<std::vector<double>> grids;
  int total = 1;
  for (const EffectParameter& par : info.parameters) {
    std::vector<double> g = par.scan;
    if (g.empty())
      for (int k = 0; k < points; ++k) g.push_back((k + 0.5) / points);  // interior: bounds are rarely the answer
    total *= static_cast<int>(g.size());
    grids.push_back(g);
  }
  std::vector<ModelEffect> trials;
  ModelEffect neutral{kind, {}};
  for (const EffectParameter& par : info.parameters)
    neutral.values.push_back(par.neutral * (par.depthFraction ? L : 1.0));
  trials.push_back(neutral);
  for (int idx = 0; idx < total; ++idx) {
    ModelEffect e{kind, {}};
    int rest = idx;
    for (int j = 0; j < p; ++j) {
      const auto& grid = grids[static_cast<std::size_t>(j)];
      const auto size = static_cast<int>(grid.size());
      const double f = grid[static_cast<std::size_t>(rest % size)];
      rest /= size;
      e.values.push_back(lo(j) + f * (hi(j) - lo(j)));
    }
    trials.push_back(e);
  }
  std::vector<ModelEffect> seeds;
  if (kind == EffectKind::ImpedanceChange)
    for (const DisagreementWindow& w : windows) {
      if (w.region != WindowRegion::Skin) continue;
      const double x = std::clamp(w.depth_m, lo(0), hi(0));
      for (double ratio : {0.7, 1.4}) seeds.push_back({kind, {x, ratio}});
    }
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    ModelEffects trial = current;
    trial.add(trials[i]);
    ranked.emplace_back(rss(model.measuredForce(), EffectExtension::simulateForce(model, soil, trial)), i);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<ModelEffect> out;
  for (std::size_t i = 0; i < ranked.size() && static_cast<int>(out.size()) < keep; ++i)
    out.push_back(trials[ranked[i].second]);
  out.insert(out.end(), seeds.begin(), seeds.end());
  return out;
}

// Refits from each start for a few iterations, then the best one to the full budget.
Fit multiStartRefit(const ForwardModel& model, const std::vector<EffectKind>& kinds, const Fit& current,
                    const std::vector<ModelEffect>& starts, int shortIterations, int iterations,
                    const Progress* progress) {
  if (starts.size() == 1) {
    ModelEffects start = current.effects;
    start.add(starts.front());
    return refit(model, kinds, current.solution.soil, start, iterations, progress);
  }
  Fit best;
  best.rss = std::numeric_limits<double>::infinity();
  for (const ModelEffect& s : starts) {
    ModelEffects start = current.effects;
    start.add(s);
    Fit f = refit(model, kinds, current.solution.soil, start, shortIterations, progress);
    if (f.rss < best.rss) best = std::move(f);
  }
  return refit(model, kinds, best.solution.soil, best.effects, iterations, progress);
}

std::string percent(double x) {
  std::ostringstream s;
  s.precision(0);
  s << std::fixed << 100.0 * x << " %";
  return s.str();
}

}  // namespace

std::string explainDiagnosis(const Diagnosis& d, const DiagnoseParams& p) {
  std::ostringstream s;
  s.precision(3);
  const bool us = p.units == units::System::US;
  auto force = [us](double f_N) {
    std::ostringstream o;
    o.precision(3);
    o << (us ? f_N / units::kip : f_N / 1000.0) << (us ? " kip" : " kN");
    return o.str();
  };
  if (d.windows.empty()) {
    s << "The smoothed Error Delta curve stays within its noise level (" << force(d.noiseLevel_N) << ") everywhere. ";
  } else {
    const DisagreementWindow& w = d.windows.front();
    s << "The smoothed Error Delta curve exceeds its noise level (" << force(d.noiseLevel_N) << ") in "
      << d.windows.size() << " window(s); the largest is " << w.from_s * 1e3 << "-" << w.to_s * 1e3 << " ms ("
      << w.meaning << "), mean error " << force(w.meanError_N) << ". ";
  }
  if (d.chosen.empty()) {
    const CandidateResult* best =
        d.rounds.empty() || d.rounds.front().candidates.empty() ? nullptr : &d.rounds.front().candidates.front();
    if (d.windows.empty()) {
      s << "No effect is chosen where the model agrees with the measurement within the noise";
      if (best)
        s << " (best: " << toString(best->effect.kind) << ", removing " << percent(best->roundImprovement)
          << " of the gap with a BIC gain of " << best->score << ")";
    } else {
      s << "No effect of the catalogue improves the match significantly";
      if (best) {
        s << " (best: " << toString(best->effect.kind) << ", removing " << percent(best->roundImprovement)
          << " of the gap with a BIC gain of " << best->score;
        if (std::isfinite(best->zeroLineScore))
          s << ", but only " << percent(best->zeroLineImprovement) << " with a gain of " << best->zeroLineScore
            << " once the accelerometer zero line may be off by up to " << d.zeroLineBound_mps2
            << " m/s2 (the velocity drift it causes looks like a soil effect)";
        s << "; needed " << p.minScore << " and " << percent(p.minImprovement) << ")";
      }
    }
    s << ": the thesis's model suffices for this blow.";
    return s.str();
  }
  for (const DiagnosisRound& r : d.rounds) {
    if (r.chosen < 0) continue;
    const CandidateResult& c = r.candidates[static_cast<std::size_t>(r.chosen)];
    const EffectInfo& info = effectInfo(c.effect.kind);
    // The values after the final refit (the round's screening values are in the candidate table).
    const ModelEffect* fitted = &c.effect;
    for (const ModelEffect& e : d.chosen.effects())
      if (e.kind == c.effect.kind) fitted = &e;
    s << "Adding " << info.name;
    if (!info.parameters.empty()) {
      s << " (";
      for (std::size_t k = 0; k < info.parameters.size(); ++k)
        s << (k ? ", " : "") << info.parameters[k].name << " = "
          << formatEffectValue(fitted->values[k], info.parameters[k], p.units);
      // "typical", not "plausible": a named effect is often outside what a sound set-up gives (a lag of 0.19 ms
      // where matched channels give below 0.1 ms), and that difference is what the field check looks for.
      s << "; typical: ";
      for (std::size_t k = 0; k < info.parameters.size(); ++k) s << (k ? "; " : "") << info.parameters[k].plausible;
      s << ")";
    }
    s << " removes " << percent(c.roundImprovement) << " of the remaining gap (BIC gain " << c.score
      << "). Why: " << info.description << "; it shows " << info.windowHint
      << ". Check in the field: " << info.fieldCheck << ". ";
  }
  s << "Match quality " << d.baselineQuality() << " -> " << d.finalQuality() << " (gap reduced by "
    << percent(d.gapReduction()) << ")";
  // Issue #20: the base MQ is not Match auto's for the same blow, and the user should know why.
  if (p.pileModel == PileModelKind::Characteristics && p.characteristicsCells > 0.0 &&
      p.characteristicsCells < kMinCellsPerTravelTime)
    s << ", on the doctor's coarser pile mesh (" << p.characteristicsCells << " cells over L/c; Match auto uses "
      << kMinCellsPerTravelTime << ", so its MQ for the same soil differs slightly)";
  s << ".";
  return s.str();
}

double residualCorrelationLength(const Eigen::VectorXd& residual) {
  const Eigen::VectorXd c = residual.array() - residual.mean();
  const double c0 = c.squaredNorm();
  if (!(c0 > 0.0)) return 1.0;
  double sum = 1.0;
  for (Eigen::Index lag = 1; lag < c.size() / 2; ++lag) {
    const double rho = c.head(c.size() - lag).dot(c.tail(c.size() - lag)) / c0;
    if (rho <= 0.0) break;
    sum += 2.0 * rho;
  }
  return sum;
}

double effectBicGain(double effectiveSamples, double rss0, double rss1, std::size_t parameters) {
  const double extra = std::max<double>(1.0, static_cast<double>(parameters));
  return effectiveSamples * std::log(rss0 / std::max(rss1, 1e-300)) - extra * std::log(effectiveSamples);
}

double gapImprovement(double quality0, double quality) { return quality0 > 0.0 ? 1.0 - quality / quality0 : 0.0; }

bool clearsThresholds(double score, double improvement, const DiagnoseParams& params) {
  return score > params.minScore && improvement >= params.minImprovement;
}

bool candidateSignificant(double score, double improvement, bool material, bool disagrees,
                          const DiagnoseParams& params) {
  return clearsThresholds(score, improvement, params) && material && disagrees;
}

double preImpactNoise(const BlowSignals& blow) {
  std::vector<double> d;
  for (Eigen::Index i = 0; i < blow.t.size() && blow.t(i) < -0.2e-3; ++i)
    d.push_back(blow.force(i) - blow.impedance_Nspm * blow.velocity(i));
  if (d.size() < 10) return 0.0;
  auto median = [](std::vector<double> x) {
    std::nth_element(x.begin(), x.begin() + static_cast<long>(x.size() / 2), x.end());
    return x[x.size() / 2];
  };
  const double m = median(d);
  for (double& x : d) x = std::fabs(x - m);
  return 1.4826 * median(d);
}

std::vector<EffectKind> defaultCandidates() {
  std::vector<EffectKind> out;
  for (const EffectInfo& e : effectCatalogue())
    if (e.kind != EffectKind::SmithDamping && e.kind != EffectKind::Plug) out.push_back(e.kind);
  return out;
}

Diagnosis diagnose(const BlowSignals& blow, const DiagnoseParams& params, const Progress* progress) {
  params.validate();
  Diagnosis d;
  auto cancelled = [&] { return progress && progress->cancelled(); };
  if (progress) progress->notify(0.0, "fitting the base model");

  // 1. The base model, method auto: the thesis routine's prediction, then the optimizer (as matchBlow),
  // on the doctor's finer pile mesh.
  ForwardModelParams fp;
  fp.elements = params.elements;
  fp.minPileMasses = params.pileMasses;
  fp.pileModel = params.pileModel;
  if (params.pileModel == PileModelKind::Characteristics && params.characteristicsCells > 0.0)
    fp.cellTime_s = characteristicsCellTime(blow, params.characteristicsCells);
  const ForwardModel model(blow, fp);
  fp.pileModel = PileModelKind::Lumped;
  fp.minPileMasses = ForwardModelParams{}.minPileMasses;
  const ForwardModel thesisModel(blow, fp);  // the thesis routine's prediction, as in matchBlow
  Progress cancelOnly;
  if (progress) cancelOnly.isCancelled = progress->isCancelled;
  const ThesisResult prediction = ThesisRoutine(thesisModel, ThesisRoutineParams{}).run(&cancelOnly);
  OptimizerParams baseParams;
  baseParams.computeRanges = false;
  const OptimizerResult base = Optimizer(model, baseParams).run(prediction.solution.soil, &cancelOnly);
  d.baseline = base.solution;
  {
    // Polish the base fit with the budget every candidate gets, so that a candidate's improvement is
    // what its effect adds and not what more iterations of the base model would give as well.
    const Fit polished = refit(model, {}, d.baseline.soil, ModelEffects{}, params.fitIterations, progress);
    const Eigen::VectorXd f0 = model.simulateForce(model.soilModel(d.baseline.soil));
    if (polished.rss < rss(model.measuredForce(), f0)) {
      d.baseline.soil = polished.solution.soil;
      d.baseline.quality = polished.solution.quality;
      d.baseline.maxDamping_N = polished.solution.maxDamping_N;
    }
  }
  d.t = model.time();
  d.measuredForce = model.measuredForce();
  d.baselineForce = model.simulateForce(model.soilModel(d.baseline.soil));
  d.final = d.baseline;
  d.finalForce = d.baselineForce;
  if (prediction.cancelled || base.status == OptimizerStatus::Cancelled || cancelled()) {
    d.status = DiagnosisStatus::Cancelled;
    d.explanation = "cancelled while fitting the base model";
    return d;
  }

  // 2. Where the base model disagrees.
  d.windows = locateDisagreement(d.t, d.measuredForce, d.baselineForce, model.windows(), blow.pile.length(),
                                 preImpactNoise(blow), params.windows, &d.noiseLevel_N);
  const double kEff = static_cast<double>(d.t.size()) / residualCorrelationLength(d.measuredForce - d.baselineForce);
  d.effectiveSamples = kEff;

  // The BIC gain of an effect of kind k whose refit brings the RSS from rss0 to rss1.
  auto score = [&](double rss0, double rss1, EffectKind k) {
    return effectBicGain(kEff, rss0, rss1, effectInfo(k).parameters.size());
  };
  const double zeroLineBound = params.zeroLineSigmas * zeroLineError(blow);
  d.zeroLineBound_mps2 = zeroLineBound;

  // 3.-5. Screen, choose, refit; repeat while an effect stays significant.
  const std::vector<EffectKind> pool = params.candidates.empty() ? defaultCandidates() : params.candidates;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int threads = params.threads > 0 ? params.threads : static_cast<int>(hw);
  Fit current{d.baseline, ModelEffects{}, d.baselineForce, rss(d.measuredForce, d.baselineForce)};
  std::vector<EffectKind> chosenKinds;
  // After a winner is added the model is fitted again as the base model was (from the thesis routine's
  // prediction, with the base fit's budget and restarts) and, warm, from the screening fit; the better one
  // stays. The screening fit starts from soil that compensated for the missing effect and can stay in
  // that valley (lag_hp25: MQ 0.016 warm, 0.0043 fresh); the next round would then score the leftover.
  auto settle = [&](Fit fit) {
    Fit warm = refit(model, chosenKinds, fit.solution.soil, fit.effects, params.finalIterations, progress,
                     params.finalRestarts);
    if (warm.rss < fit.rss) fit = std::move(warm);
    Fit fresh = refit(model, chosenKinds, prediction.solution.soil, fit.effects, baseParams.maxIterations, progress,
                      baseParams.restarts);
    if (fresh.rss < fit.rss) fit = std::move(fresh);
    return fit;
  };
  for (int round = 0; round < params.maxRounds && !cancelled(); ++round) {
    std::vector<EffectKind> todo;
    for (EffectKind k : pool)
      if (std::find(chosenKinds.begin(), chosenKinds.end(), k) == chosenKinds.end()) todo.push_back(k);
    if (todo.empty()) break;
    std::vector<Fit> fits(todo.size());
    // parallelFor keeps one byte per candidate: the std::vector<bool> this loop used packed them into shared
    // words that the workers wrote concurrently (a data race, issue #17; tests/core/ThreadsTest.cpp).
    const std::vector<unsigned char> done = parallelFor(
        static_cast<int>(todo.size()), threads,
        [&](int c) {
          const auto i = static_cast<std::size_t>(c);
          std::vector<EffectKind> kinds = chosenKinds;
          kinds.push_back(todo[i]);
          const std::vector<ModelEffect> starts = scanStarts(model, current.solution.soil, current.effects, todo[i],
                                                             params.scanPoints, d.windows, params.starts);
          fits[i] =
              multiStartRefit(model, kinds, current, starts, params.startIterations, params.fitIterations, progress);
        },
        cancelled);
    if (cancelled()) break;
    auto indexOf = [&](EffectKind k) {
      return static_cast<std::size_t>(std::find(todo.begin(), todo.end(), k) - todo.begin());
    };

    DiagnosisRound r;
    for (std::size_t i = 0; i < todo.size(); ++i) {
      if (!done[i]) continue;
      CandidateResult c;
      c.effect = fits[i].effects.effects().back();
      c.solution = fits[i].solution;
      c.quality = fits[i].solution.quality;
      c.matchQuality = c.quality.quality;
      c.improvement = gapImprovement(d.baselineQuality(), c.matchQuality);
      c.roundImprovement = gapImprovement(current.solution.quality.quality, c.matchQuality);
      c.score = score(current.rss, fits[i].rss, c.effect.kind);
      c.material = c.effect.material(blow.pile.length());
      // Only where the model disagrees beyond the noise: with no disagreement window the gap is noise that a
      // flexible effect can fit too (f60_mixed on the characteristics model: hardening, BIC gain 11, 55 %
      // of a gap of MQ 0.005 with the Error Delta curve inside its noise everywhere).
      c.significant = candidateSignificant(c.score, c.roundImprovement, c.material, !d.windows.empty(), params);
      r.candidates.push_back(c);
    }
    std::sort(r.candidates.begin(), r.candidates.end(),
              [](const CandidateResult& a, const CandidateResult& b) { return a.score > b.score; });
    // The winner: the best-scoring significant candidate that stays significant when the round's model and
    // the candidate may both correct the accelerometer zero line within zeroLineSigmas standard errors of
    // the motion baseline. A zero-line error integrates into a velocity drift that grows through the record,
    // and a soil effect can mimic it: f60_mixed (no hidden effect, its baseline 4.9 m/s^2, 3.5 standard errors, off)
    // had hardening at a BIC gain of 16.5 and 56 % of the gap; with the offset in both models it is not named. The
    // offset is one unknown in both, so its BIC penalty cancels; its bound is the baseline's own error.
    std::optional<Fit> nullWithZeroLine;
    // Warm from the fit at hand with the budget of a candidate refit (a fresh start from the thesis
    // routine's prediction found no better optimum on f60_mixed or harden_steel18).
    auto withZeroLine = [&](const std::vector<EffectKind>& kinds, const Fit& from) {
      return refit(model, kinds, from.solution.soil, from.effects, params.fitIterations, progress, 0, zeroLineBound);
    };
    for (std::size_t i = 0; i < r.candidates.size() && r.chosen < 0; ++i) {
      if (cancelled()) break;  // an unchecked candidate is not named
      CandidateResult& c = r.candidates[i];
      if (!c.significant) continue;
      if (zeroLineBound > 0.0) {
        if (!nullWithZeroLine) nullWithZeroLine = withZeroLine(chosenKinds, current);
        const Fit& fit = fits[indexOf(c.effect.kind)];
        std::vector<EffectKind> kinds = chosenKinds;
        kinds.push_back(c.effect.kind);
        const Fit alt = withZeroLine(kinds, fit);
        c.zeroLineScore = score(nullWithZeroLine->rss, alt.rss, c.effect.kind);
        c.zeroLineImprovement =
            gapImprovement(nullWithZeroLine->solution.quality.quality, alt.solution.quality.quality);
        c.significant = clearsThresholds(c.zeroLineScore, c.zeroLineImprovement, params);
      }
      if (c.significant) r.chosen = static_cast<int>(i);
    }
    if (r.chosen >= 0) {
      const EffectKind k = r.candidates[static_cast<std::size_t>(r.chosen)].effect.kind;
      chosenKinds.push_back(k);
      for (std::size_t i = 0; i < todo.size(); ++i)
        if (todo[i] == k) current = settle(fits[i]);  // 5. refit with the winner in the model
    }
    d.rounds.push_back(r);
    if (progress) progress->notify(static_cast<double>(round + 1) / params.maxRounds, "screened the candidates");
    if (r.chosen < 0) break;
  }
  if (cancelled()) d.status = DiagnosisStatus::Cancelled;

  d.chosen = current.effects;
  d.final = current.solution;
  d.finalForce = current.force;
  for (const DisagreementWindow& w : d.windows) {
    WindowResidual wr{w, 0.0, 0.0};
    int count = 0;
    for (Eigen::Index i = 0; i < d.t.size(); ++i) {
      if (d.t(i) < w.from_s || d.t(i) > w.to_s) continue;
      wr.meanAbsBefore_N += std::fabs(d.measuredForce(i) - d.baselineForce(i));
      wr.meanAbsAfter_N += std::fabs(d.measuredForce(i) - d.finalForce(i));
      ++count;
    }
    if (count > 0) {
      wr.meanAbsBefore_N /= count;
      wr.meanAbsAfter_N /= count;
    }
    d.windowResiduals.push_back(wr);
  }
  d.explanation = explainDiagnosis(d, params);
  if (progress) progress->notify(1.0, "diagnosis finished");
  return d;
}

}  // namespace dm
