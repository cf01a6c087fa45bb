#pragma once
//! \file EffectMatch.h
//! Matching (method auto) with model effects added by hand: held at the given values or fitted with the soil.

#include "common/Progress.h"
#include "diagnose/ModelEffects.h"
#include "match/MatchStatus.h"
#include "match/Optimizer.h"
#include "match/Solution.h"
#include "record/BlowSignals.h"

#include "solver/PileSolver.h"

namespace dm {

//! The match with effects.
struct EffectMatchResult {
  Solution solution;     //!< method "auto"; quality with the effects (and the signal lag) in the model
  ModelEffects effects;  //!< as given, or fitted
  OptimizerStatus status = OptimizerStatus::Converged;
  MatchStatus matchStatus = MatchStatus::FunctionTolerance;  //!< the criterion that stopped the optimizer
};

//! The thesis routine's prediction, then the optimizer on \p elements soil elements with \p effects in the
//! model; with \p fitEffects their parameters are fitted from the given values, else held. Throws
//! std::invalid_argument for unusable input or effect values outside their bounds.
EffectMatchResult matchWithEffects(const BlowSignals& blow, int elements, const ModelEffects& effects, bool fitEffects,
                                   const Progress* progress = nullptr,
                                   PileModelKind pileModel = PileModelKind::Characteristics);

}  // namespace dm
