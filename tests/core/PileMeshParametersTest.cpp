// ForwardModel::pileMeshParameters (ElementMap::spread) on a subdivided lumped pile and on the
// characteristics mesh: the toe point carries the toe element alone, and the lowest skin element's share
// there goes to the point above, so S0 and damping are kept whole and the skin keeps its law.
// Regressions: (1) a toe with S0 = 0 and quake 0 under a loaded skin element gave that mass S0 > 0 with
// quake 0, and building the soil model threw; (2) the toe mass dropped the skin damping of its share
// (243,610 -> 240,550 N s/m in one case) and turned its skin friction into the compression-only toe law.

#include <gtest/gtest.h>

#include "TestHelpers.h"
#include "match/ForwardModel.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

dm::BlowSignals blow() {
  return dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/toledo_slow_rise.csv")));
}

//! n = 10 elements, all skin elements 40 kN, quake 2.5 mm, damping 30 kN s/m; the toe as given.
dm::SoilParameters skinOnly(double toeUltimate_N, double toeQuake_m, double toeDamping_Nspm = 0.0) {
  dm::SoilParameters s = dm::SoilParameters::zeros(10);
  for (int e = 1; e < 9; ++e) {  // element 0 stays free (the parameterization keeps it so)
    s.ultimate_N(e) = 40e3;
    s.quake_m(e) = 2.5e-3;
    s.damping_Nspm(e) = 30e3;
  }
  s.ultimate_N(9) = toeUltimate_N;
  s.quake_m(9) = toeQuake_m;
  s.damping_Nspm(9) = toeDamping_Nspm;
  return s;
}

dm::ForwardModelParams model(dm::PileModelKind kind) {
  dm::ForwardModelParams p;
  p.pileModel = kind;
  return p;
}

class PileMesh : public ::testing::TestWithParam<dm::PileModelKind> {};

TEST_P(PileMesh, ToeWithoutResistanceCarriesNoSkinAndTheSoilModelBuilds) {
  const dm::ForwardModel fm(blow(), model(GetParam()));
  ASSERT_GT(fm.meshPoints(), fm.elements()) << "the regression needs a subdivided pile";
  const dm::SoilParameters soil = skinOnly(0.0, 0.0);
  dm::SoilParameters mesh;
  ASSERT_NO_THROW(mesh = fm.pileMeshParameters(soil));
  ASSERT_NO_THROW(mesh.validate());
  const int toe = static_cast<int>(mesh.size()) - 1;
  EXPECT_EQ(mesh.ultimate_N(toe), 0.0) << "the toe point carries the toe element only";
  EXPECT_GT(mesh.ultimate_N(toe - 1), 0.0) << "the skin share went to the point above";
  EXPECT_EQ(mesh.quake_m(toe - 1), soil.quake_m(8));
  EXPECT_NEAR(mesh.ultimate_N.sum(), soil.ultimate_N.sum(), 1e-6) << "S_o is kept";
  EXPECT_NO_THROW((void)fm.simulate(fm.soilModel(soil)));
}

TEST_P(PileMesh, ToeKeepsItsOwnLawAndTheSkinKeepsAllItsDamping) {
  const dm::ForwardModel fm(blow(), model(GetParam()));
  const dm::SoilParameters soil = skinOnly(100e3, 5e-3, 50e3);
  const dm::SoilParameters mesh = fm.pileMeshParameters(soil);
  const int toe = static_cast<int>(mesh.size()) - 1;
  EXPECT_EQ(mesh.quake_m(toe), 5e-3);
  EXPECT_DOUBLE_EQ(mesh.ultimate_N(toe), 100e3);
  EXPECT_DOUBLE_EQ(mesh.damping_Nspm(toe), 50e3);
  EXPECT_NEAR(mesh.damping_Nspm.sum(), soil.damping_Nspm.sum(), 1e-6) << "no damping is dropped";
  EXPECT_NEAR(mesh.ultimate_N.sum(), soil.ultimate_N.sum(), 1e-6);
  // The lowest skin element's share sits on skin points, which carry tension (C.4); the toe law does not.
  const dm::SoilModel laws = fm.soilModel(soil);
  EXPECT_NE(laws.law(toe - 1)->describe().find("skin"), std::string::npos) << laws.law(toe - 1)->describe();
  EXPECT_NE(laws.law(toe)->describe().find("toe"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(BothPileModels, PileMesh,
                         ::testing::Values(dm::PileModelKind::Lumped, dm::PileModelKind::Characteristics),
                         [](const ::testing::TestParamInfo<dm::PileModelKind>& p) {
                           return std::string(dm::toString(p.param));
                         });

}  // namespace
