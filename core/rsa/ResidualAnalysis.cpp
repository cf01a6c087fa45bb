#include "rsa/ResidualAnalysis.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dm {

const char* toString(RsaTermination t) {
  switch (t) {
    case RsaTermination::Converged:
      return "converged";
    case RsaTermination::BlowLimit:
      return "blow limit";
    case RsaTermination::NoRestState:
      return "no rest state";
    case RsaTermination::AnalysisFailed:
      return "analysis failed";
    case RsaTermination::Cancelled:
      return "cancelled";
  }
  return "?";
}

void RsaOptions::validate() const {
  if (!(tolerance > 0.0 && tolerance <= 0.1)) throw std::invalid_argument("RSA tolerance must be in (0, 0.1] of R_o");
  if (maxBlows < 1 || maxBlows > 100) throw std::invalid_argument("RSA blows must be in [1, 100]");
  rest.validate();
}

void replayCommits(SoilModel& soil, const SolverResult& result) {
  soil.reset();
  if (soil.size() == 0) return;
  if (result.u.rows() != soil.size() || result.v.rows() != soil.size())
    throw std::invalid_argument("replayCommits: the result has no histories for every mesh point");
  for (int j = 1; j < result.steps(); ++j)
    for (int i = 0; i < soil.size(); ++i)
      if (ResistanceLaw* law = soil.law(i)) law->commit(result.u(i, j), result.v(i, j), result.t(j));
}

RestState restStateOf(const SoilModel& soil, const LumpedPile& pile, const Eigen::VectorXd& start, double t_s,
                      const RestStateOptions& options) {
  std::vector<RestSpring> springs;
  for (int i = 0; i < soil.size(); ++i)
    if (const ResistanceLaw* law = soil.law(i)) springs.push_back({i, law});
  return RestStateSolver(pile.stiffness, options).solve(springs, start, t_s);
}

RsaResult residualState(const ForwardModel& model, const SoilParameters& soil, const ModelEffects& effects,
                        const RsaOptions& options, const Eigen::VectorXd& start, const Progress* progress) {
  options.validate();
  if (model.params().lockedIn_N.size() != 0)
    throw std::invalid_argument("RSA: the forward model already holds locked-in forces");
  if (effects.has(EffectKind::ResidualForce))
    throw std::invalid_argument("RSA finds the residual forces itself: it does not combine with residual_force");
  if (!model.pile().cracked.empty())  // RestStateSolver's chain is linear; a cracked one is not (PileCrackZone)
    throw std::invalid_argument("RSA: the rest state is found on a linear pile, not one cracked in tension");
  if (!model.blow().pile.splices().empty())  // nor one with a splice's slack and tension limit (PileSplice)
    throw std::invalid_argument("RSA: the rest state is found on a linear pile, not one with a splice");
  const int points = model.meshPoints();
  if (start.size() != 0 && start.size() != points) throw std::invalid_argument("RSA: start has the wrong size");
  const SoilParameters mesh = model.pileMeshParameters(soil);
  const LumpedPile& pile = model.pile();

  RsaResult res;
  res.capacity_N = soil.totalUltimate();
  res.tolerance_N = options.tolerance * res.capacity_N;
  Eigen::VectorXd locked = Eigen::VectorXd::Zero(points);
  if (start.size() == points) locked = start;
  std::ostringstream msg;
  res.termination = RsaTermination::BlowLimit;
  for (int b = 1; b <= options.maxBlows; ++b) {
    if (progress && progress->cancelled()) {
      res.termination = RsaTermination::Cancelled;
      msg << "RSA cancelled after " << res.blows << " blows";
      break;
    }
    SoilModel laws = effects.soilModel(mesh, pile, locked);
    const SolverResult run = model.simulate(laws);
    res.blows = b;
    if (!run.ok()) {
      res.termination = RsaTermination::AnalysisFailed;
      msg << "RSA stopped at blow " << b << ": the analysis failed (" << run.message << ")";
      break;
    }
    replayCommits(laws, run);
    const double tEnd = run.t(run.steps() - 1);
    const RestState rest = restStateOf(laws, pile, run.u.col(run.steps() - 1), tEnd, options.rest);
    if (!rest.converged()) {
      res.termination = RsaTermination::NoRestState;
      msg << "RSA stopped at blow " << b << ": " << rest.message;
      break;
    }
    Eigen::VectorXd next = locked;  // locked-in force plus the change at rest, each law's own (clamped) value
    int k = 0;
    for (int i = 0; i < points; ++i) {
      if (const ResistanceLaw* law = laws.law(i)) {
        next(i) = law->lockedInForce() + rest.springForce_N(k++);
      } else {
        next(i) = 0.0;
      }
    }
    const double change = (next - locked).cwiseAbs().maxCoeff();
    res.maxChange_N.push_back(change);
    locked = next;
    if (progress) progress->notify(static_cast<double>(b) / options.maxBlows, "residual stress analysis");
    if (change <= res.tolerance_N) {
      res.termination = RsaTermination::Converged;
      msg << "RSA converged after " << b << " blows: the largest change of a residual force was " << change
          << " N <= " << options.tolerance * 100.0 << " % of R_o = " << res.tolerance_N << " N";
      break;
    }
  }
  if (res.termination == RsaTermination::BlowLimit)
    msg << "RSA did not converge in " << options.maxBlows << " blows: the last change of a residual force was "
        << (res.maxChange_N.empty() ? 0.0 : res.maxChange_N.back()) << " N > " << options.tolerance * 100.0
        << " % of R_o = " << res.tolerance_N << " N";
  res.message = msg.str();
  res.meshForce_N = locked;
  // The pile forces from the soil forces by equilibrium from the free head, N_i = -sum_{j <= i} R_j
  // (compression positive): the same as the chain's at rest, and exact where a locked-in force was clamped.
  res.pileForce_N.resize(points - 1);
  double sum = 0.0;
  for (int i = 0; i + 1 < points; ++i) {
    sum += locked(i);
    res.pileForce_N(i) = -sum;
  }
  res.elementForce_N = model.elementMap().gather(locked);
  res.toeForce_N = locked(points - 1);
  res.skinForce_N = locked.head(points - 1).sum();
  return res;
}

}  // namespace dm
