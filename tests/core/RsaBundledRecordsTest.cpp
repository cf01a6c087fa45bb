// RSA converges on every bundled record (data/*.csv), or says why not: the residual state of the soil the
// thesis routine finds for each record, on the matcher's default forward model (characteristics, N = 10).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "match/ForwardModel.h"
#include "match/ThesisRoutine.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "rsa/ResidualAnalysis.h"

namespace dm {
namespace {

TEST(RsaBundledRecords, ResidualStateConvergesOrSaysWhy) {
  int records = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("data"))) {
    if (entry.path().extension() != ".csv") continue;
    ++records;
    const BlowSignals blow = condition(RecordReader().readFile(entry.path().string()));
    ForwardModelParams lumped;
    lumped.pileModel = PileModelKind::Lumped;
    const SoilParameters soil = ThesisRoutine(ForwardModel(blow, lumped), {}).run().solution.soil;
    const RsaResult r = residualState(ForwardModel(blow), soil, ModelEffects{});
    std::printf("%-28s R_o %6.0f kN: %-10s blows %2d, residual toe %6.1f kN, skin %6.1f kN; %s\n",
                entry.path().filename().string().c_str(), r.capacity_N / 1e3, toString(r.termination), r.blows,
                r.toeForce_N / 1e3, r.skinForce_N / 1e3, r.message.c_str());
    EXPECT_FALSE(r.message.empty());
    EXPECT_TRUE(r.converged()) << entry.path() << ": " << r.message;
    // At rest the head carries no force: the skin holds what the toe pushes.
    EXPECT_NEAR(r.toeForce_N + r.skinForce_N, 0.0, 1e-6 * r.capacity_N) << entry.path();
    EXPECT_GE(r.toeForce_N, 0.0);  // the toe carries no tension (C.5)
  }
  EXPECT_GE(records, 5);
}

// The rest state is found on a linear spring chain: a pile with a splice (slack, tension limit) is refused, not
// analysed as if it were continuous.
TEST(RsaBundledRecords, APileWithASpliceIsRefused) {
  BlowSignals blow = condition(RecordReader().readFile(test::sourcePath("data/f60_mixed.csv")));
  const SoilParameters soil = SoilParameters::zeros(10);
  EXPECT_NO_THROW((void)residualState(ForwardModel(blow), soil, ModelEffects{}));
  blow.pile.setSplices({PileSplice{0.5 * blow.pile.length(), 2e-3, 0.0}});
  EXPECT_THROW((void)residualState(ForwardModel(blow), soil, ModelEffects{}), std::invalid_argument);
}

// Regression: an RSA match whose fit stopped on the optimizer's time limit (a loaded machine) reported "RSA
// converged", its soil hardly moved from the start, so its residual state agreed with the one it started from.
TEST(RsaBundledRecords, AMatchStoppedByItsTimeLimitIsNotCalledConverged) {
  const BlowSignals blow = condition(RecordReader().readFile(test::sourcePath("data/f60_mixed.csv")));
  MatchRequest req;
  req.rsa = true;
  req.optimizer.timeLimit_s = 0.05;
  const MatchReport rep = matchBlow(blow, req);
  ASSERT_TRUE(rep.rsa.has_value());
  EXPECT_EQ(rep.status, MatchStatus::TimeLimit);
  EXPECT_FALSE(rep.rsa->converged);
  EXPECT_NE(rep.rsa->message.find("time limit"), std::string::npos) << rep.rsa->message;
}

}  // namespace
}  // namespace dm
