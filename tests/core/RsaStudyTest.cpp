// When residual stress analysis (RSA) matters: issue #18, section 1. Two piles are each driven by five blows
// in a generated sequence (RecordGenerator::generateSequence: every blow starts from the rest state of the
// blow before; the truth holds the residual forces). Blow 5 is matched with and without --rsa.
// NO INVERSE CRIME: the sequence is generated with the generator's characteristics pile at 100 soil elements
// (its own hammer, cushion and cell grid, the rest state on its own rod); it is matched with the matcher's
// default, the characteristics model with N = 10 soil elements on its own mesh (96 cells over L/c).
// - a long, flexible friction pile (40 m steel pipe, 80 % shaft): the skin locks a large toe force in, and a
//   match that starts from zero must explain the early toe response with a larger toe (the bias);
// - a short end-bearing pile (12 m concrete, 20 % shaft): little skin to hold a residual toe force.
// Each record is conditioned with the zero line through the observed set (ZeroLine::FinalSet, the set of the
// blow from the driving log; here the truth's final gauge displacement), as an engineer enters it: the
// accelerometer noise integrates into a velocity drift (0.5 mm of displacement by 4 L/c), which moves the rest
// state of the repeated blows (the true soil on the matcher's mesh: 248 kN at the toe with the zero line,
// 287 kN without it on a 13 L/c record) and the late part of the match.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "DropHammerModel.h"
#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"

namespace dm {
namespace {

struct Row {
  std::string pile;
  double truthToe = 0.0, truthShaft = 0.0, truthResidualToe = 0.0;
  double toeWithout = 0.0, shaftWithout = 0.0, toeWith = 0.0, shaftWith = 0.0, residualToe = 0.0;
  bool converged = false;
  std::string message;
};

double err(double v, double truth) { return (v - truth) / truth; }

Row study(const std::string& name, const nlohmann::json& model) {
  const std::vector<SynthResult> blows = RecordGenerator(SynthModel::fromJson(model)).generateSequence(5);
  const SynthResult& b5 = blows.back();
  EXPECT_EQ(b5.truth.sequenceBlow, 5);
  MatchRequest req;  // the matcher's defaults: characteristics, N = 10
  req.rsa = true;
  req.optimizer.timeLimit_s = 900.0;  // the study measures accuracy: a loaded machine must not stop a fit
  // The generated shaft starts at the gauges: without the embedment the top element carries no soil (A3.6)
  // and the true soil, its top share moved down, fits the blow 3x worse than the truth itself.
  req.embedment_m = b5.truth.pile.length();
  ConditioningParams conditioning;
  conditioning.zeroLine = ZeroLine::FinalSet;
  conditioning.finalSet_m = b5.truth.finalTopDisplacement_m;
  const MatchReport rep = matchBlow(condition(b5.record, conditioning), req);
  EXPECT_TRUE(rep.rsa.has_value());
  Row r;
  r.pile = name;
  r.truthToe = b5.truth.toeUltimate_N;
  r.truthShaft = b5.truth.shaftUltimate_N;
  r.truthResidualToe = b5.truth.residualToeStart_N;
  if (!rep.rsa) return r;
  r.toeWithout = rep.rsa->toeWithout_N;
  r.shaftWithout = rep.rsa->shaftWithout_N;
  r.toeWith = rep.rsa->toeWith_N;
  r.shaftWith = rep.rsa->shaftWith_N;
  r.residualToe = rep.rsa->state.toeForce_N;
  r.converged = rep.rsa->converged;
  r.message = rep.rsa->message;
  return r;
}

void print(const Row& r) {
  std::printf(
      "%-26s %7.0f %7.0f %7.0f | %7.0f (%+5.1f%%) %7.0f (%+5.1f%%) | %7.0f (%+5.1f%%) %7.0f (%+5.1f%%) %7.0f "
      "(%+5.1f%%)\n",
      r.pile.c_str(), r.truthToe / 1e3, r.truthShaft / 1e3, r.truthResidualToe / 1e3, r.toeWithout / 1e3,
      100 * err(r.toeWithout, r.truthToe), r.shaftWithout / 1e3, 100 * err(r.shaftWithout, r.truthShaft),
      r.toeWith / 1e3, 100 * err(r.toeWith, r.truthToe), r.shaftWith / 1e3, 100 * err(r.shaftWith, r.truthShaft),
      r.residualToe / 1e3, 100 * err(r.residualToe, r.truthResidualToe));
  std::printf("  %s\n", r.message.c_str());
}

TEST(RsaStudy, Blow5OfASequenceWithAndWithoutRsa) {
  const nlohmann::json steel = {
      {"length_m", 40.0}, {"area_cm2", 150.0}, {"modulus_GPa", 210.0}, {"density_kgpm3", 7850.0}};
  // (the acceptance, issue #18: with RSA, toe and shaft within 10 % and the residual toe force within 20 %)
  const Row friction = study("friction 40 m steel, 80 %", test::dropHammerModel("RSA friction", 1801, steel, 100,
                                                                                {1600.0, 400.0, 5.0}, 4000.0, 1.0));
  const Row bearing = study(
      "end-bearing 12 m concrete",
      test::dropHammerModel("RSA end bearing", 1801, test::concretePile12m(), 100, {250.0, 1000.0, 5.0}, 5000.0, 0.6));
  std::printf(
      "RSA study: blow 5 of a 5-blow sequence; generated: characteristics pile, 100 soil elements; matched: "
      "characteristics, N = 10 (kN; errors against the truth)\n");
  std::printf("%-26s %7s %7s %7s | %16s %16s | %16s %16s %16s\n", "pile", "toe", "shaft", "res.toe", "toe no RSA",
              "shaft no RSA", "toe RSA", "shaft RSA", "res.toe RSA");
  print(friction);
  print(bearing);
  // Both piles: the residual state of the final soil agrees with the one its match started from.
  EXPECT_TRUE(friction.converged) << friction.message;
  EXPECT_TRUE(bearing.converged) << bearing.message;
  // When RSA matters: the truth locks in a larger part of the toe in the long friction pile ...
  EXPECT_GT(friction.truthResidualToe / friction.truthToe, bearing.truthResidualToe / bearing.truthToe);
  // ... and there the match without RSA is biased (a toe far too small, the locked-in toe force read as shaft)
  // and RSA removes the bias. Without RSA the end-bearing pile's shaft is too large as well.
  EXPECT_GT(std::fabs(err(friction.toeWithout, friction.truthToe)), 0.30);
  EXPECT_GT(err(bearing.shaftWithout, bearing.truthShaft), 0.20);
  for (const Row* r : {&friction, &bearing}) {
    SCOPED_TRACE(r->pile);
    EXPECT_LT(std::fabs(err(r->toeWith, r->truthToe)), 0.10);
    EXPECT_LT(std::fabs(err(r->shaftWith, r->truthShaft)), 0.10);
    EXPECT_LT(std::fabs(err(r->residualToe, r->truthResidualToe)), 0.20);
    // RSA removes the bias: each error with RSA is smaller than without.
    EXPECT_LT(std::fabs(err(r->toeWith, r->truthToe)), std::fabs(err(r->toeWithout, r->truthToe)));
    EXPECT_LT(std::fabs(err(r->shaftWith, r->truthShaft)), std::fabs(err(r->shaftWithout, r->truthShaft)));
  }
}

}  // namespace
}  // namespace dm
