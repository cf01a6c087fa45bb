#include "diagnose/EffectMatch.h"

#include "diagnose/EffectExtension.h"
#include "match/ThesisRoutine.h"

namespace dm {

EffectMatchResult matchWithEffects(const BlowSignals& blow, int elements, const ModelEffects& effects, bool fitEffects,
                                   const Progress* progress, PileModelKind pileModel) {
  ForwardModelParams fp;
  fp.elements = elements;
  fp.pileModel = PileModelKind::Lumped;
  const ForwardModel thesisModel(blow, fp);  // the thesis routine's prediction, as in matchBlow
  fp.pileModel = pileModel;
  const ForwardModel model(blow, fp);
  for (const ModelEffect& e : effects.effects()) e.validate(blow.pile.length());
  std::vector<EffectKind> kinds;
  if (fitEffects)
    for (const ModelEffect& e : effects.effects()) kinds.push_back(e.kind);
  const EffectExtension ext(model, kinds, fitEffects ? ModelEffects{} : effects);
  const SoilParameters start = ThesisRoutine(thesisModel, ThesisRoutineParams{}).run(progress).solution.soil;
  OptimizerParams op;
  op.computeRanges = false;  // the ranges profile the thesis's model, not this one
  const OptimizerResult r =
      Optimizer(model, op, &ext).run(start, fitEffects ? ext.unknowns(effects) : Eigen::VectorXd(), progress);
  EffectMatchResult out;
  out.solution = r.solution;
  out.effects = ext.effects(r.extension);
  out.status = r.status;
  out.matchStatus = r.matchStatus();
  return out;
}

}  // namespace dm
