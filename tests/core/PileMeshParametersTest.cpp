// ForwardModel::pileMeshParameters on a subdivided pile: the toe mass carries the toe element and its
// share of the lowest skin element. Regression: a toe with S0 = 0 and quake 0 under a loaded skin element
// gave that mass S0 > 0 with quake 0, and building the soil model threw "soil quake must be > 0 when
// S0 > 0". The shared spring now yields at the skin element's quake.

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
dm::SoilParameters skinOnly(double toeUltimate_N, double toeQuake_m) {
  dm::SoilParameters s = dm::SoilParameters::zeros(10);
  for (int e = 1; e < 9; ++e) {  // element 0 stays free (the parameterization keeps it so)
    s.ultimate_N(e) = 40e3;
    s.quake_m(e) = 2.5e-3;
    s.damping_Nspm(e) = 30e3;
  }
  s.ultimate_N(9) = toeUltimate_N;
  s.quake_m(9) = toeQuake_m;
  return s;
}

TEST(PileMeshParameters, ToeWithoutResistanceTakesTheSkinQuakeForItsSkinShare) {
  const dm::ForwardModel model(blow());
  ASSERT_GT(model.subdivisions(), 1) << "the regression needs a subdivided pile";
  const dm::SoilParameters soil = skinOnly(0.0, 0.0);
  ASSERT_NO_THROW(soil.validate());
  dm::SoilParameters mesh;
  ASSERT_NO_THROW(mesh = model.pileMeshParameters(soil));
  ASSERT_NO_THROW(mesh.validate());
  const int toe = static_cast<int>(mesh.size()) - 1;
  EXPECT_GT(mesh.ultimate_N(toe), 0.0) << "the toe mass keeps its share of element 9's skin";
  EXPECT_EQ(mesh.quake_m(toe), soil.quake_m(8));
  EXPECT_NEAR(mesh.ultimate_N.sum(), soil.ultimate_N.sum(), 1e-6) << "S_o is kept";
  // The model that threw before now runs.
  EXPECT_NO_THROW((void)model.simulate(model.soilModel(soil)));
}

TEST(PileMeshParameters, ToeWithResistanceKeepsItsOwnQuake) {
  const dm::ForwardModel model(blow());
  const dm::SoilParameters soil = skinOnly(100e3, 5e-3);
  const dm::SoilParameters mesh = model.pileMeshParameters(soil);
  EXPECT_EQ(mesh.quake_m(mesh.size() - 1), 5e-3);
}

}  // namespace
