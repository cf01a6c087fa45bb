// The Chapter III study on synthetic twins (issue #7 §4): the twins follow the thesis tables (the CLI
// end to end, `twins` and `batch` over them: CliThesisTwinsTest.cpp).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "BundledData.h"
#include "TestHelpers.h"
#include "record/RecordError.h"
#include "stats/CsvTable.h"
#include "synth/ThesisTwins.h"
#include "units/Units.h"

namespace {

using dm::test::bundledTwinSpecs;

TEST(ThesisTwins, SpecsAreTheTwentyOneSetsOfTables31To41) {
  const auto specs = bundledTwinSpecs();
  ASSERT_EQ(specs.size(), 21U);
  EXPECT_EQ(specs.front().dataSet, "3");
  for (std::size_t i = 1; i < specs.size(); ++i) EXPECT_EQ(specs[i].dataSet, std::to_string(i + 4));
  const dm::CsvTable t33 = dm::CsvTable::readFile(dm::test::sourcePath("data/thesis/table_3_3.csv"));
  for (const auto& s : specs) {
    int row = -1;
    for (int r = 0; r < t33.rowCount(); ++r)
      if (t33.cell(r, 0) == s.dataSet) row = r;
    ASSERT_GE(row, 0) << s.dataSet;
    // R_o = S_o + S_p from Table 3.3 (set 6's printed R_o 36 is a misprint of 136; 12: S_o 138 + 66).
    EXPECT_NEAR(s.capacity_N() / dm::units::kip, *t33.number(row, 5) + *t33.number(row, 4), 1e-9) << s.dataSet;
    double sum = 0.0;
    for (double w : s.shearWeights) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_EQ(s.shearWeights[0], 0.0) << "element 1 never carries resistance (thesis)";
    EXPECT_FALSE(s.shearBasis.empty());
  }
  EXPECT_NEAR(specs[0].length_m / dm::units::ft, 82.0, 1e-9);       // 531-76
  EXPECT_NEAR(specs[0].toeQuake_m / dm::units::inch, 0.09, 1e-12);  // Table 2.1
  EXPECT_NEAR(specs[6].dampingZ[9], 0.394, 1e-12);                  // set 10, Table 4.1
  EXPECT_NEAR(specs[6].shearWeights[9], 57.3 / 157.4, 2e-3);        // Table A3.2 col. 7
  EXPECT_EQ(specs[0].hammer, "delmag-d12");
  EXPECT_EQ(specs[1].hammer, "link-belt-440");
}

TEST(ThesisTwins, ModelCarriesTheSpecTotalsAndTable41Dampings) {
  const auto specs = bundledTwinSpecs();
  const dm::TwinSpec& s = specs[6];  // set 10, F-60A
  const dm::SynthModel m = dm::ThesisTwins::model(s, 9.6 * dm::units::ft, 1.0);
  const double z = m.pile.impedanceAtTop();
  EXPECT_NEAR(z / dm::units::kipPerFtPerS, 30.0e6 * 9.82 / 17000.0 / 1000.0, 1e-6);
  EXPECT_NEAR(m.soil.shaftUltimate_N + m.soil.toeUltimate_N, s.capacity_N(), 1e-6 * s.capacity_N());
  EXPECT_NEAR(m.soil.toeDamping_Nspm, 0.394 * z, 1e-9 * z);
  const auto e = dm::SynthSoilElements::distribute(m.soil, 300, m.pile.length());
  // Damping by Table 4.1, element band by element band, independent of the shear split.
  const int perBand = 30;
  for (int band = 0; band < 9; ++band) {
    double d = 0.0, u = 0.0;
    for (int k = band * perBand; k < (band + 1) * perBand; ++k) {
      d += e.skinDamping_Nspm[static_cast<std::size_t>(k)];
      u += e.skinUltimate_N[static_cast<std::size_t>(k)];
    }
    EXPECT_NEAR(d, s.dampingZ[static_cast<std::size_t>(band)] * z, 1e-6 * z) << "band " << band;
    EXPECT_NEAR(u, s.shearWeights[static_cast<std::size_t>(band)] * s.capacity_N(), 1e-6 * s.capacity_N());
  }
  EXPECT_THROW((void)dm::ThesisTwins::model(s, 0.0, 1.0), std::invalid_argument);
}

TEST(ThesisTwins, BadShearSplitNamesFileAndLine) {
  const auto path = dm::test::tempRoot() / "twins_bad_split.csv";
  {
    std::ofstream f(path);
    f << "data_set,pile_name,e1,e2,e3,e4,e5,e6,e7,e8,e9,e10,basis\n3,x,0,0,0,0,0,0,0,0,0,1,ok\n99,x,0,0,0,0,0,0,0,0,0,"
         "1,no\n";
  }
  try {
    (void)dm::ThesisTwins::readSpecs(dm::test::sourcePath("data/thesis"), path.string());
    FAIL() << "no error";
  } catch (const dm::RecordError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("data set 99"), std::string::npos) << e.what();
  }
}

}  // namespace
