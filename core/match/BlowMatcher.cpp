#include "match/BlowMatcher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "delta/DeltaCurves.h"
#include "diagnose/EffectExtension.h"
#include "match/ForwardModel.h"
#include "match/SolutionReport.h"
#include "rsa/RsaExtension.h"
#include "simplified/SimplifiedMethods.h"
#include "statics/StaticAnalysis.h"

namespace dm {

MatchMethod parseMatchMethod(const std::string& text) {
  if (text == "auto") return MatchMethod::Auto;
  if (text == "thesis") return MatchMethod::Thesis;
  throw std::invalid_argument("unknown method '" + text + "' (expected auto or thesis)");
}

const char* toString(MatchMethod m) { return m == MatchMethod::Auto ? "auto" : "thesis"; }

void MatchRequest::validate() const {
  if (elements < 3 || elements > 200) throw std::invalid_argument("elements must be in [3, 200]");
  if (!(caseDamping >= 0.0 && caseDamping <= kMaxCaseDamping)) throw std::invalid_argument("J_c must be in [0, 1.5]");
  if (!(std::isfinite(tensionRatio) && tensionRatio > 0.0))
    throw std::invalid_argument("the tension/compression skin ratio must be finite and > 0");
  optimizer.validate();
  thesis.validate();
  if (start && start->size() != elements) throw std::invalid_argument("warm start has the wrong number of elements");
  if (lumpedPileMasses != 0 && (lumpedPileMasses < 2 || lumpedPileMasses > 2000))
    throw std::invalid_argument("lumped pile masses must be 0 (default) or in [2, 2000]");
  if (embedment_m && !(*embedment_m > 0.0 && std::isfinite(*embedment_m)))
    throw std::invalid_argument("embedment must be a positive length");
  if (embedment_m && method != MatchMethod::Auto) throw std::invalid_argument("an embedment needs method auto");
  if (!effects.empty() && method != MatchMethod::Auto) throw std::invalid_argument("model effects need method auto");
  if (!effects.empty() && embedment_m)
    throw std::invalid_argument("model effects do not combine with an embedment yet");
  if (fitEffects && effects.empty()) throw std::invalid_argument("fitting effects needs effects");
  if (rsa && method != MatchMethod::Auto) throw std::invalid_argument("RSA needs method auto");
  if (rsa && effects.has(EffectKind::ResidualForce))
    throw std::invalid_argument("RSA finds the residual forces itself: it does not combine with residual_force");
  if (rsa) rsaOptions.validate();
  if (rsa && (rsaMatches < 1 || rsaMatches > 20)) throw std::invalid_argument("RSA matches must be in [1, 20]");
  if (lockedIn_N.size() != 0 && method != MatchMethod::Auto)
    throw std::invalid_argument("locked-in forces need method auto");
}

namespace {
double orNaN(bool valid, double v) { return valid ? v : std::numeric_limits<double>::quiet_NaN(); }
}  // namespace

PhaseSummary simplifiedPhases(const BlowSignals& blow, double jc) {
  PhaseSummary p{};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  p = PhaseSummary{nan, nan, nan, nan, nan, nan};
  // Each method may not apply to a given record (no zero velocity, record too short): NaN then.
  const PhaseResult r1 = phaseI(blow);
  p.phaseI_N = orNaN(r1.valid, r1.capacity_N);
  const PhaseResult r2 = phaseII(blow);
  p.phaseII_N = orNaN(r2.valid, r2.capacity_N);
  PhaseResult r2a = phaseIIA(blow, PhaseIIAVariant::ZeroVelocity);
  if (!r2a.valid) r2a = phaseIIA(blow, PhaseIIAVariant::MinimumVelocity);
  p.phaseIIA_N = orNaN(r2a.valid, r2a.capacity_N);
  const PhaseIIIResult r3 = phaseIII(blow, measuredDelta(blow));
  p.phaseIII_shear_N = orNaN(r3.valid, r3.shear_N);
  p.phaseIII_maxDamping_N = orNaN(r3.valid, r3.maxDamping_N);
  try {
    p.caseRsp_N = caseRsp(blow, jc);
  } catch (const std::invalid_argument&) {
    p.caseRsp_N = nan;  // record too short for t_m + 2L/c
  }
  return p;
}

namespace {
//! Method auto from the thesis routine: the routine's share of the progress bar (it takes about a fifth of
//! the time on the bundled records).
constexpr double kThesisShare = 0.2;
}  // namespace

namespace {
MatchReport matchWithRsa(const BlowSignals& blow, const MatchRequest& request, const Progress* progress);
}  // namespace

MatchReport matchBlow(const BlowSignals& blow, const MatchRequest& request, const Progress* progress) {
  request.validate();
  if (request.rsa) return matchWithRsa(blow, request, progress);
  for (const ModelEffect& e : request.effects.effects()) e.validate(blow.pile.length());
  const auto t0 = std::chrono::steady_clock::now();
  ForwardModelParams fp;
  fp.elements = request.elements;
  fp.pileModel = PileModelKind::Lumped;
  const ForwardModel thesisModel(blow, fp);  // the thesis routine's C and E matrices are lumped (App. A1)
  fp.pileModel = request.method == MatchMethod::Thesis ? PileModelKind::Lumped : request.pileModel;
  if (request.method == MatchMethod::Auto && request.lumpedPileMasses > 0) fp.minPileMasses = request.lumpedPileMasses;
  if (request.embedment_m) fp.soilTop_m = std::max(0.0, blow.pile.length() - *request.embedment_m);
  fp.lockedIn_N = request.lockedIn_N;  // RSA: the blow from the residual state
  const ForwardModel matchModel(blow, fp);
  const ForwardModel& model = request.method == MatchMethod::Thesis ? thesisModel : matchModel;
  MatchReport rep;
  rep.method = request.method;

  if (request.method == MatchMethod::Thesis) {
    const ThesisResult tr = ThesisRoutine(thesisModel, request.thesis).run(progress);
    rep.solution = tr.solution;
    rep.iterations = tr.analyses;
    rep.cancelled = tr.cancelled;
    rep.status = tr.cancelled ? MatchStatus::Cancelled : MatchStatus::ThesisFinished;
    rep.statusMessage = criterion(rep.status);  // "cancelled" or "thesis routine finished"
  } else {
    SoilParameters start;
    if (request.start) {
      start = *request.start;
    } else {
      // The optimizer starts from the thesis routine (issue contract) plus its seeded restarts.
      const Progress stage = progress ? progress->within(0.0, kThesisShare) : Progress{};
      start = ThesisRoutine(thesisModel, request.thesis).run(progress ? &stage : nullptr).solution.soil;
    }
    // The optimizer's 0..1 after the thesis routine's share, so that the fraction never goes back.
    const Progress fitting = progress ? progress->within(request.start ? 0.0 : kThesisShare, 1.0) : Progress{};
    OptimizerParams op = request.optimizer;
    if (request.embedment_m) {
      op.parameterization.firstSoilElement = model.firstSoilElement();
      for (int e = 0; e < model.firstSoilElement(); ++e) start.ultimate_N(e) = 0.0;  // above the soil
    }
    OptimizerResult opt;
    if (request.effects.empty()) {
      opt = Optimizer(model, op).run(start, progress ? &fitting : nullptr);
    } else {
      // The effects' parameters are unknowns next to the soil (fitEffects), else held in the model.
      std::vector<EffectKind> kinds;
      if (request.fitEffects)
        for (const ModelEffect& e : request.effects.effects()) kinds.push_back(e.kind);
      const EffectExtension ext(model, kinds, request.fitEffects ? ModelEffects{} : request.effects);
      op.computeRanges = false;  // the profiles are made for the thesis's model, not for one with effects
      const Eigen::VectorXd x0 = request.fitEffects ? ext.unknowns(request.effects) : Eigen::VectorXd();
      opt = Optimizer(model, op, &ext).run(start, x0, progress ? &fitting : nullptr);
      rep.effects = ext.effects(opt.extension);
    }
    rep.solution = opt.solution;
    rep.iterations = opt.iterations;
    rep.cancelled = opt.status == OptimizerStatus::Cancelled;
    rep.status = opt.matchStatus();
    rep.statusMessage = opt.stopReason;
  }
  completeMatchReport(model, blow, request.caseDamping, rep, request.tensionRatio);  // (A2, A3.7)
  rep.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.solution.runtime_s = rep.runtime_s;
  return rep;
}

namespace {

// The analysis length of RSA's repeated blows, L/c after t_m: the whole record up to the forward model's
// limit. A short stiff pile still rings (and its skin still slips) at 8 L/c: the rest state taken there held
// 161 kN at the toe of the RSA study's end-bearing pile, the whole record 95-114 kN, the generator's 101 kN.
constexpr double kRsaAnalysis_Lc = 20.0;

// The search of the matches from a residual state. The match without RSA puts the locked-in toe force into
// the shaft (a toe far too small), so the basin of the soil that fits with RSA can lie far from that start:
// the RSA matches take the user's restarts (none: the RSA study's friction pile stayed at toe 203 kN of 400).
// And the quakes are freed (5 x the thesis's 0.12 in, ParameterizationOptions::freeQuakes): the residual toe
// force grows with the toe quake (5 / 3.05 / 2 mm lock in 247 / 184 / 123 kN in that pile), so the thesis's
// cap, set for analyses from an unstressed pile, forced a wrong trade of toe quake for toe resistance there.
void rsaSearch(OptimizerParams& op, const OptimizerParams& user) {
  op.restarts = user.restarts;
  op.parameterization.freeQuakes = true;
}

// The match of RSA: see MatchRequest::rsa.
MatchReport matchWithRsa(const BlowSignals& blow, const MatchRequest& request, const Progress* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  MatchRequest plain = request;
  plain.rsa = false;
  plain.lockedIn_N.resize(0);
  const int stages = request.rsaMatches + 1;
  const auto stage = [&](int k) {
    return progress ? progress->within(static_cast<double>(k) / stages, static_cast<double>(k + 1) / stages)
                    : Progress{};
  };
  Progress p0 = stage(0);
  MatchReport rep = matchBlow(blow, plain, progress ? &p0 : nullptr);
  RsaReport rsa;
  rsa.capacityWithout_N = rep.solution.capacity();
  rsa.toeWithout_N = rep.solution.toeCapacity();
  rsa.shaftWithout_N = rep.solution.shaftCapacity();
  // The residual state on the forward model of the match (its mesh), without locked-in forces of its own.
  ForwardModelParams fp;
  fp.elements = request.elements;
  fp.pileModel = request.pileModel;
  if (request.lumpedPileMasses > 0) fp.minPileMasses = request.lumpedPileMasses;
  if (request.embedment_m) fp.soilTop_m = std::max(0.0, blow.pile.length() - *request.embedment_m);
  const ForwardModel model(blow, fp);
  // The repeated blows run to 8 L/c after t_m where the record allows (the match window stays at 4 L/c):
  // the rest state is taken nearer rest. The mesh is the same (the cells come from the record).
  ForwardModelParams sp = fp;
  sp.windowEnd_Lc = std::max(fp.windowEnd_Lc, kRsaAnalysis_Lc);
  const ForwardModel stateModel(blow, sp);
  RsaResult state = residualState(stateModel, rep.solution.soil, rep.effects, request.rsaOptions);
  std::ostringstream msg;
  bool stopped = false;
  for (int k = 1; k <= request.rsaMatches && !rep.cancelled; ++k) {
    if (!state.converged()) {
      msg << "RSA not converged for the soil of match " << k - 1 << ": " << state.message;
      stopped = true;
      break;
    }
    if (request.effects.empty()) {
      // Each trial soil starts from its own residual state (RsaExtension: from the last state, with the blows
      // that state took plus one), so that the optimizer sees how the locked-in toe force grows with the toe.
      OptimizerParams op = request.optimizer;
      // The soil's first element as in the match without RSA: with an embedment the top element may carry
      // soil, and a parameterization without it would drop that soil from the start (A3.6 otherwise).
      if (request.embedment_m) op.parameterization.firstSoilElement = model.firstSoilElement();
      rsaSearch(op, request.optimizer);
      op.computeRanges = false;  // the profiles are made for the model without locked-in forces
      const RsaExtension ext(model, stateModel, ModelEffects{}, state.meshForce_N,
                             std::min(state.blows + 1, request.rsaOptions.maxBlows));
      Progress pk = stage(k);
      const OptimizerResult opt =
          Optimizer(model, op, &ext).run(rep.solution.soil, Eigen::VectorXd(), progress ? &pk : nullptr);
      rep.solution = opt.solution;
      rep.iterations += opt.iterations;
      rep.cancelled = opt.status == OptimizerStatus::Cancelled;
      rep.status = opt.matchStatus();
      rep.statusMessage = opt.stopReason;
      ForwardModelParams held = fp;
      held.lockedIn_N = ext.lockedIn(rep.solution.soil);
      completeMatchReport(ForwardModel(blow, held), blow, request.caseDamping, rep);
    } else {
      // With effects: the match holds the residual state of the last soil (EffectExtension's model).
      MatchRequest held = plain;
      held.start = rep.solution.soil;
      held.lockedIn_N = state.meshForce_N;
      if (request.fitEffects) held.effects = rep.effects;  // go on from the fitted values
      rsaSearch(held.optimizer, request.optimizer);
      held.optimizer.computeRanges = false;
      Progress pk = stage(k);
      rep = matchBlow(blow, held, progress ? &pk : nullptr);
    }
    rsa.matches = k;
    if (rep.status == MatchStatus::TimeLimit) {
      // A fit stopped by the clock has not found the soil of this residual state: the state it leaves would
      // agree with the one it started from only because the soil hardly moved (seen on a loaded machine).
      msg << "RSA stopped at match " << k << ": the optimizer reached its time limit of "
          << request.optimizer.timeLimit_s << " s (" << rep.statusMessage << "); the residual state is not converged";
      stopped = true;
      break;
    }
    RsaResult next = residualState(stateModel, rep.solution.soil, rep.effects, request.rsaOptions, state.meshForce_N);
    rsa.changeBetweenMatches_N = (next.meshForce_N - state.meshForce_N).cwiseAbs().maxCoeff();
    state = std::move(next);
    if (!state.converged()) {
      msg << "RSA not converged for the soil of match " << k << ": " << state.message;
      stopped = true;
      break;
    }
    if (rsa.changeBetweenMatches_N <= state.tolerance_N) {
      rsa.converged = true;
      msg << "RSA converged: " << k << " matches from the residual state; the residual forces of the final soil "
          << "differ from those the match started from by at most " << rsa.changeBetweenMatches_N
          << " N <= " << request.rsaOptions.tolerance * 100.0 << " % of R_o = " << state.tolerance_N << " N ("
          << state.blows << " blows for the last state)";
      break;
    }
  }
  if (!rsa.converged && !stopped)
    msg << "RSA did not converge in " << request.rsaMatches << " matches: the residual forces still changed by "
        << rsa.changeBetweenMatches_N << " N > " << state.tolerance_N << " N over the last";
  rsa.message = msg.str();
  rsa.capacityWith_N = rep.solution.capacity();
  rsa.toeWith_N = rep.solution.toeCapacity();
  rsa.shaftWith_N = rep.solution.shaftCapacity();
  const double toeS0 = rep.solution.toe();
  rsa.rhoEquivalent = toeS0 > 0.0 ? state.toeForce_N / toeS0 : 0.0;
  rsa.state = std::move(state);
  rep.rsa = std::move(rsa);
  rep.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.solution.runtime_s = rep.runtime_s;
  return rep;
}

}  // namespace

}  // namespace dm
