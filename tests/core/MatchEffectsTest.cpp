// matchBlow with model effects by hand (issue #17): `match --effect` ran a full match, threw its solution
// away, fitted again with the effects (matchWithEffects) and cleared the static curve. Now one matchBlow
// with MatchRequest::effects does the effect fit: its solution is the one the optimizer finds on the model
// with the effects from the thesis routine's start, and the report's iterations, pile model, final analysis
// and static curve belong to that solution.

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "TestHelpers.h"
#include "diagnose/EffectExtension.h"
#include "diagnose/ModelEffects.h"
#include "match/BlowMatcher.h"
#include "match/ForwardModel.h"
#include "match/Optimizer.h"
#include "match/ThesisRoutine.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

const dm::BlowSignals& lagBlow() {
  static const dm::BlowSignals b =
      dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/doctor/lag_steel18.csv")));
  return b;
}

dm::ModelEffects lag(double tau_s) { return dm::ModelEffects({dm::ModelEffect{dm::EffectKind::SignalLag, {tau_s}}}); }

// What matchWithEffects did: the thesis routine's start on the lumped model, then the optimizer with the
// effects (held, or their parameters fitted) on the model of the request, without the range profiles.
struct Reference {
  dm::OptimizerResult result;
  dm::ModelEffects effects;
};
Reference referenceFit(const dm::BlowSignals& blow, const dm::MatchRequest& req) {
  dm::ForwardModelParams fp;
  fp.elements = req.elements;
  fp.pileModel = dm::PileModelKind::Lumped;
  const dm::ForwardModel thesisModel(blow, fp);
  fp.pileModel = req.pileModel;
  const dm::ForwardModel model(blow, fp);
  std::vector<dm::EffectKind> kinds;
  if (req.fitEffects)
    for (const dm::ModelEffect& e : req.effects.effects()) kinds.push_back(e.kind);
  const dm::EffectExtension ext(model, kinds, req.fitEffects ? dm::ModelEffects{} : req.effects);
  const dm::SoilParameters start = dm::ThesisRoutine(thesisModel, req.thesis).run().solution.soil;
  dm::OptimizerParams op = req.optimizer;
  op.computeRanges = false;
  Reference ref;
  ref.result =
      dm::Optimizer(model, op, &ext).run(start, req.fitEffects ? ext.unknowns(req.effects) : Eigen::VectorXd());
  ref.effects = ext.effects(ref.result.extension);
  return ref;
}

void expectSameFit(const dm::MatchReport& rep, const Reference& ref) {
  const dm::Solution& a = rep.solution;
  const dm::Solution& b = ref.result.solution;
  ASSERT_EQ(a.soil.size(), b.soil.size());
  for (int e = 0; e < a.soil.size(); ++e) {
    EXPECT_EQ(a.soil.ultimate_N(e), b.soil.ultimate_N(e)) << "element " << e;
    EXPECT_EQ(a.soil.quake_m(e), b.soil.quake_m(e)) << "element " << e;
    EXPECT_EQ(a.soil.damping_Nspm(e), b.soil.damping_Nspm(e)) << "element " << e;
  }
  EXPECT_EQ(a.capacityRange_N, b.capacityRange_N);
  EXPECT_EQ(a.quality.quality, b.quality.quality);
  EXPECT_EQ(a.quality.e1, b.quality.e1);
  EXPECT_EQ(a.maxDamping_N, b.maxDamping_N);
  // The report's iterations are those of this fit (the CLI printed those of the thrown-away plain match).
  EXPECT_EQ(rep.iterations, ref.result.iterations);
  EXPECT_EQ(rep.statusMessage, ref.result.stopReason);
  ASSERT_EQ(rep.effects.effects().size(), ref.effects.effects().size());
  for (std::size_t k = 0; k < rep.effects.effects().size(); ++k)
    EXPECT_EQ(rep.effects.effects()[k].values, ref.effects.effects()[k].values);
}

TEST(MatchEffects, HeldEffectIsOneFitWhoseStaticCurveAndAnalysisAreItsOwn) {
  const dm::BlowSignals& blow = lagBlow();
  dm::MatchRequest req;
  req.effects = lag(0.0002);
  const dm::MatchReport rep = dm::matchBlow(blow, req);
  expectSameFit(rep, referenceFit(blow, req));
  EXPECT_EQ(rep.effects.signalLag_s(), 0.0002);  // held
  // The static curve (bug: it was cleared) is that of the reported soil: it ends at R_u = S_o + S_p.
  ASSERT_GE(rep.staticCurve.points.size(), 2u);
  EXPECT_NEAR(rep.staticCurve.points.back().load_N, rep.solution.capacity(), 1e-6 * rep.solution.capacity());
  EXPECT_EQ(rep.solution.precompressionShare_N.size(), rep.solution.soil.size());
  // The final analysis is that of the soil with the effect in the model.
  dm::ForwardModelParams fp;
  fp.elements = req.elements;
  const dm::ForwardModel model(blow, fp);
  const dm::SolverResult fin = dm::EffectExtension::simulate(model, rep.solution.soil, rep.effects);
  EXPECT_EQ(rep.maxTopDisplacement_m, fin.topDisplacement.maxCoeff());
}

TEST(MatchEffects, FittedEffectIsOneFitFromTheGivenValues) {
  const dm::BlowSignals& blow = lagBlow();
  dm::MatchRequest req;
  req.effects = lag(0.0001);
  req.fitEffects = true;
  const dm::MatchReport rep = dm::matchBlow(blow, req);
  expectSameFit(rep, referenceFit(blow, req));
  EXPECT_NE(rep.effects.signalLag_s(), 0.0001);  // fitted, not held
}

TEST(MatchEffects, StaticCurveIsLeftOutWhereAnEffectChangesTheStaticResponse) {
  const dm::BlowSignals b =
      dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/doctor/gap_conc16.csv")));
  dm::MatchRequest req;
  req.pileModel = dm::PileModelKind::Lumped;
  req.effects = dm::ModelEffects({dm::ModelEffect{dm::EffectKind::ToeGap, {0.001}}});
  req.optimizer.restarts = 0;
  req.optimizer.maxIterations = 8;
  const dm::MatchReport rep = dm::matchBlow(b, req);
  ASSERT_GT(rep.solution.shearTotal(), 0.0);
  EXPECT_TRUE(rep.staticCurve.points.empty());  // the static analysis knows no toe gap
  EXPECT_EQ(rep.solution.precompressionShare_N.size(), 0);
  // Bug: the effect fit's solution said characteristics whatever the pile model was.
  EXPECT_EQ(rep.solution.pileModel, dm::PileModelKind::Lumped);
}

TEST(MatchEffects, BadRequestsThrowBeforeAnyWork) {
  const dm::BlowSignals& blow = lagBlow();
  dm::MatchRequest req;
  req.effects = lag(0.0002);
  req.method = dm::MatchMethod::Thesis;
  EXPECT_THROW((void)dm::matchBlow(blow, req), std::invalid_argument);
  req.method = dm::MatchMethod::Auto;
  req.embedment_m = 10.0;
  EXPECT_THROW((void)dm::matchBlow(blow, req), std::invalid_argument);
  req.embedment_m.reset();
  req.effects = lag(0.01);  // beyond the bounds of tau
  EXPECT_THROW((void)dm::matchBlow(blow, req), std::invalid_argument);
  req.effects = dm::ModelEffects{};
  req.fitEffects = true;  // nothing to fit
  EXPECT_THROW(req.validate(), std::invalid_argument);
  req.fitEffects = false;
  EXPECT_NO_THROW(req.validate());
}

TEST(MatchEffects, OnlyHardeningToeGapResidualForceAndImpedanceChangeChangeTheStatics) {
  for (const dm::EffectInfo& info : dm::effectCatalogue()) {
    dm::ModelEffect e{info.kind, std::vector<double>(info.parameters.size(), 0.0)};
    const bool expected = info.kind == dm::EffectKind::Hardening || info.kind == dm::EffectKind::ToeGap ||
                          info.kind == dm::EffectKind::ResidualForce || info.kind == dm::EffectKind::ImpedanceChange;
    EXPECT_EQ(dm::ModelEffects({e}).changesStatics(), expected) << info.name;
  }
  EXPECT_FALSE(dm::ModelEffects{}.changesStatics());
}

}  // namespace
