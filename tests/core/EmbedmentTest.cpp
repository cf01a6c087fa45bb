// Embedment (issue #16): "a pile whose skin friction starts at the surface can be matched: the top element
// carries soil where the embedment says so". Records of the recovery set (data/recovery/lumped: generated
// with the lumped chain at 300 elements, shaft from the gauges down) matched with the characteristics model
// (the other pile model, no inverse crime), without and with the embedment.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "match/ElementMap.h"
#include "match/ForwardModel.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

struct Truth {
  double capacity = 0.0, toe = 0.0;
};

Truth truthOf(const std::string& name) {
  const nlohmann::json t =
      nlohmann::json::parse(std::ifstream(dm::test::sourcePath("data/recovery/lumped/" + name + ".truth.json")));
  return {t["capacity_N"].get<double>(), t["soil"]["toe_ultimate_N"].get<double>()};
}

dm::BlowSignals blowOf(const std::string& name) {
  return dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/recovery/lumped/" + name + ".csv")));
}

TEST(Embedment, NotGivenKeepsTheThesisElements) {
  const dm::BlowSignals blow = blowOf("rs19");
  dm::ForwardModelParams p;
  const dm::ForwardModel a(blow, p);
  p.soilTop_m = -1.0;
  const dm::ForwardModel b(blow, p);
  EXPECT_EQ(a.firstSoilElement(), 1);
  for (int e = 0; e < a.elements(); ++e) {
    EXPECT_DOUBLE_EQ(a.elementMap().topDepth(e), b.elementMap().topDepth(e));
    EXPECT_DOUBLE_EQ(a.elementDepth(e),
                     e + 1 < a.elements()
                         ? (e == a.elements() - 2 ? blow.pile.length() : (e + 1) * blow.pile.length() / 10)
                         : blow.pile.length());
  }
}

TEST(Embedment, ElementSoilActsOverTheEmbeddedPartOnly) {
  const dm::BlowSignals blow = blowOf("rs19");
  const double L = blow.pile.length();
  dm::ForwardModelParams p;
  p.soilTop_m = 0.25 * L;  // 75 % of the pile in the soil: elements 0 and 1 above, element 2 half in
  for (const auto kind : {dm::PileModelKind::Characteristics, dm::PileModelKind::Lumped}) {
    p.pileModel = kind;
    const dm::ForwardModel m(blow, p);
    EXPECT_EQ(m.firstSoilElement(), 2);
    EXPECT_TRUE(m.elementMap().massesOf(0).empty());
    EXPECT_TRUE(m.elementMap().massesOf(1).empty());
    EXPECT_NEAR(m.elementMap().topDepth(2), 0.25 * L, 1e-12);
    EXPECT_NEAR(m.elementMap().bottomDepth(2), 0.3 * L, 1e-12);
    EXPECT_NEAR(m.elementMap().topDepth(3), 0.3 * L, 1e-12);
    // The spread soil lies below the soil top: no mesh point whose tributary ends above it carries any.
    dm::SoilParameters soil = dm::SoilParameters::zeros(10);
    for (int e = 0; e < 10; ++e) {
      soil.ultimate_N(e) = 1.0e5;
      soil.quake_m(e) = 2.5e-3;
    }
    const dm::SoilParameters mesh = m.pileMeshParameters(soil);
    for (int j = 0; j < mesh.size(); ++j) {
      if (m.pile().depth_m(j) <= 0.25 * L - 1e-9) {
        EXPECT_EQ(mesh.ultimate_N(j), 0.0) << j;
      }
    }
    EXPECT_NEAR(mesh.totalUltimate(), 8.0e5, 1.0);  // elements 2..9: the soil of 0 and 1 acts nowhere
  }
}

// Skin friction from the gauges down (uniform shaft, 89 % of the capacity on rs19, 83 % on rs16): without
// the embedment the top tenth of the shaft has no element to sit in; with it given (the whole pile below the
// gauges is in the soil) the match is closer to the truth.
TEST(Embedment, ShaftFromTheSurfaceMatchesBetterWithTheEmbedment) {
  double errWithout = 0.0, errWith = 0.0;
  for (const std::string name : {"rs19", "rs16"}) {
    const dm::BlowSignals blow = blowOf(name);
    const Truth t = truthOf(name);
    dm::MatchRequest req;
    const dm::MatchReport without = dm::matchBlow(blow, req);
    req.embedment_m = blow.pile.length();
    const dm::MatchReport with = dm::matchBlow(blow, req);
    EXPECT_EQ(without.solution.soil.ultimate_N(0), 0.0);
    EXPECT_GT(with.solution.soil.ultimate_N(0), 0.0) << name << ": the top element carries soil";
    EXPECT_DOUBLE_EQ(with.elementTopDepth_m.front(), 0.0);
    const double shaft = t.capacity - t.toe;
    const double eWithout = std::fabs(without.solution.toeCapacity() / t.toe - 1.0) +
                            std::fabs(without.solution.shaftCapacity() / shaft - 1.0);
    const double eWith =
        std::fabs(with.solution.toeCapacity() / t.toe - 1.0) + std::fabs(with.solution.shaftCapacity() / shaft - 1.0);
    std::printf("%s: |toe err| + |shaft err| without embedment %.1f %%, with %.1f %%\n", name.c_str(), 100 * eWithout,
                100 * eWith);
    errWithout += eWithout;
    errWith += eWith;
  }
  EXPECT_LT(errWith, errWithout);
}

TEST(Embedment, NeedsMethodAutoAndAPositiveLength) {
  dm::MatchRequest req;
  req.embedment_m = 0.0;
  EXPECT_THROW(req.validate(), std::invalid_argument);
  req.embedment_m = 5.0;
  EXPECT_NO_THROW(req.validate());
  req.method = dm::MatchMethod::Thesis;
  EXPECT_THROW(req.validate(), std::invalid_argument);
}

}  // namespace
