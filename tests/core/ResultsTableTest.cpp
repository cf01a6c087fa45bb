// The standard results table (issue #18, item 4): the force in the pile at R_u against the last stage of
// the static analysis (A2), the sums, the damping factors by hand, and the CSV in both unit systems.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "PhysicsFixtures.h"
#include "statics/ResultsTable.h"
#include "statics/ResultsTableCsv.h"
#include "statics/StaticAnalysis.h"
#include "units/Units.h"

namespace {

using dm::ResultsTable;

struct Case {
  dm::SoilParameters soil;
  Eigen::VectorXd top, bottom;
  double Z = 0.0;
};

//! Six elements on F-60: no soil on the top element (A3.6), a varied skin and a toe.
Case sixElements() {
  Case c;
  const int n = 6;
  const double L = dm::test::f60Pile().length();
  c.soil.ultimate_N.resize(n);
  c.soil.ultimate_N << 0.0, 20e3, 35e3, 50e3, 65e3, 120e3;
  c.soil.quake_m.resize(n);
  c.soil.quake_m << 2.54e-3, 2.0e-3, 2.5e-3, 3.0e-3, 2.2e-3, 4.0e-3;
  c.soil.damping_Nspm.resize(n);
  c.soil.damping_Nspm << 0.0, 8e3, 10e3, 12e3, 15e3, 40e3;
  c.top.resize(n);
  c.bottom.resize(n);
  for (int e = 0; e < n - 1; ++e) {
    c.top(e) = e * L / (n - 1);
    c.bottom(e) = (e + 1) * L / (n - 1);
  }
  c.top(n - 1) = c.bottom(n - 1) = L;
  c.Z = dm::test::f60Pile().impedanceAtTop();
  return c;
}

TEST(ResultsTable, ForceInPileAtRuIsTheLastStageOfTheStaticAnalysis) {
  const Case c = sixElements();
  dm::ResultsTableParams params;
  params.perimeter_m = 0.5;
  params.toeArea_m2 = 0.02;
  const ResultsTable t = ResultsTable::build(c.soil, c.top, c.bottom, c.Z, 0.02, 0.012, params);
  ASSERT_EQ(t.rows().size(), 6u);

  // The thesis's own model: one lumped mass per element (A2); at the last point every spring is at S_0,
  // and the pile spring below mass i carries k (u_i - u_{i+1}).
  const dm::LumpedPile pile = dm::test::f60Pile().discretize(6);
  dm::StaticAnalysisParams sp;
  sp.topSoil = true;
  const dm::StaticCurve curve = dm::StaticAnalysis(sp).run(pile, c.soil);
  const dm::StaticPoint& ult = curve.ultimatePoint();
  for (int e = 0; e + 1 < 6; ++e)
    EXPECT_NEAR(t.rows()[e].pileForce_N, ult.pileForce_N(e), 1e-6 * curve.ultimate_N) << "element " << e + 1;
  EXPECT_NEAR(t.rows()[5].pileForce_N, ult.soilForce_N(5), 1e-6 * curve.ultimate_N) << "toe";

  // Sums, running sum, unit values, damping factors and quakes by hand.
  double sum = 0.0;
  for (int e = 0; e < 6; ++e) {
    const ResultsTable::Row& r = t.rows()[e];
    sum += c.soil.ultimate_N(e);
    EXPECT_DOUBLE_EQ(r.runningSum_N, sum);
    EXPECT_DOUBLE_EQ(r.ultimate_N, c.soil.ultimate_N(e));
    EXPECT_DOUBLE_EQ(r.quake_m, c.soil.quake_m(e));
    EXPECT_EQ(r.toe, e == 5);
    if (e == 0) {
      EXPECT_TRUE(std::isnan(r.smithDamping_spm)) << "no R_u, no Smith factor";
    } else {
      EXPECT_NEAR(r.smithDamping_spm, c.soil.damping_Nspm(e) / c.soil.ultimate_N(e), 1e-15);
    }
    if (e < 5) {
      const double perLength = c.soil.ultimate_N(e) / (c.bottom(e) - c.top(e));
      EXPECT_NEAR(r.perLength_Npm, perLength, 1e-9 * perLength + 1e-12);
      EXPECT_NEAR(r.perArea_Pa, perLength / 0.5, 1e-9 * perLength + 1e-12);
    } else {
      EXPECT_TRUE(std::isnan(r.perLength_Npm));
      EXPECT_NEAR(r.perArea_Pa, 120e3 / 0.02, 1e-6);
    }
  }
  const ResultsTable::Totals& s = t.totals();
  EXPECT_DOUBLE_EQ(s.shaft_N, 170e3);
  EXPECT_DOUBLE_EQ(s.toe_N, 120e3);
  EXPECT_DOUBLE_EQ(s.ultimate_N, 290e3);
  EXPECT_NEAR(s.smithShaft_spm, 45e3 / 170e3, 1e-15);  // sum d / R_s
  EXPECT_NEAR(s.smithToe_spm, 40e3 / 120e3, 1e-15);
  EXPECT_NEAR(s.caseShaft, 45e3 / c.Z, 1e-15);  // J_c = sum d / Z
  EXPECT_NEAR(s.caseToe, 40e3 / c.Z, 1e-15);
  EXPECT_NEAR(s.caseTotal, 85e3 / c.Z, 1e-15);
  EXPECT_NEAR(s.quakeShaft_m, (20e3 * 2.0e-3 + 35e3 * 2.5e-3 + 50e3 * 3.0e-3 + 65e3 * 2.2e-3) / 170e3, 1e-15);
  EXPECT_DOUBLE_EQ(s.quakeToe_m, 4.0e-3);
  EXPECT_DOUBLE_EQ(s.maxDisplacement_m, 0.02);
  EXPECT_DOUBLE_EQ(s.finalDisplacement_m, 0.012);
}

TEST(ResultsTable, UnknownPerimeterLeavesTheAreaColumnEmptyAndBadInputThrows) {
  const Case c = sixElements();
  const ResultsTable t = ResultsTable::build(c.soil, c.top, c.bottom, c.Z, 0.0, 0.0);
  EXPECT_TRUE(std::isnan(t.rows()[2].perArea_Pa));
  EXPECT_THROW(ResultsTable::build(c.soil, c.top.head(3), c.bottom, c.Z, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(ResultsTable::build(c.soil, c.top, c.bottom, 0.0, 0.0, 0.0), std::invalid_argument);
  dm::ResultsTableParams bad;
  bad.perimeter_m = -1.0;
  EXPECT_THROW(ResultsTable::build(c.soil, c.top, c.bottom, c.Z, 0.0, 0.0, bad), std::invalid_argument);
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(ResultsTable, CsvHasAHeaderWithUnitsAndConvertsToUsCustomary) {
  const Case c = sixElements();
  dm::ResultsTableParams params;
  params.perimeter_m = 0.5;
  const ResultsTable t = ResultsTable::build(c.soil, c.top, c.bottom, c.Z, 0.02, 0.012, params);
  for (const dm::units::System system : {dm::units::System::SI, dm::units::System::US}) {
    std::ostringstream out;
    dm::writeResultsTableCsv(out, t, system);
    const auto rows = parseCsv(out.str());
    ASSERT_GE(rows.size(), 8u);
    const bool us = system == dm::units::System::US;
    const std::vector<std::string> header = us ? std::vector<std::string>{"element [-]",
                                                                          "depth_top [ft]",
                                                                          "depth [ft]",
                                                                          "Ru [kip]",
                                                                          "force_in_pile [kip]",
                                                                          "sum_Ru [kip]",
                                                                          "unit_resistance [kip/ft]",
                                                                          "unit_resistance [ksf]",
                                                                          "smith_damping [s/ft]",
                                                                          "quake [in]",
                                                                          "damping [kip s/ft]"}
                                               : std::vector<std::string>{"element [-]",
                                                                          "depth_top [m]",
                                                                          "depth [m]",
                                                                          "Ru [kN]",
                                                                          "force_in_pile [kN]",
                                                                          "sum_Ru [kN]",
                                                                          "unit_resistance [kN/m]",
                                                                          "unit_resistance [kPa]",
                                                                          "smith_damping [s/m]",
                                                                          "quake [mm]",
                                                                          "damping [kN s/m]"};
    EXPECT_EQ(rows[0], header);
    for (int e = 0; e < 6; ++e) {
      const auto& r = rows[static_cast<std::size_t>(e + 1)];
      ASSERT_EQ(r.size(), header.size()) << "row " << e + 1;
      const ResultsTable::Row& want = t.rows()[static_cast<std::size_t>(e)];
      const double force = us ? dm::units::kip : dm::units::kN;
      EXPECT_NEAR(std::stod(r[3]), want.ultimate_N / force, 1e-5 * std::abs(want.ultimate_N / force) + 1e-9);
      EXPECT_NEAR(std::stod(r[4]), want.pileForce_N / force, 1e-5 * want.pileForce_N / force + 1e-9);
      EXPECT_NEAR(std::stod(r[9]), want.quake_m / (us ? dm::units::inch : 1e-3), 1e-5 * want.quake_m * 1e3);
      if (e > 0 && e < 5) {
        const double ksf = dm::units::kip / (dm::units::ft * dm::units::ft);
        EXPECT_NEAR(std::stod(r[7]), want.perArea_Pa / (us ? ksf : 1e3), 1e-5 * want.perArea_Pa / (us ? ksf : 1e3));
        EXPECT_NEAR(std::stod(r[8]), want.smithDamping_spm * (us ? dm::units::ft : 1.0), 1e-5 * want.smithDamping_spm);
      }
    }
    EXPECT_EQ(rows[1][8], "") << "element 1 has no R_u: no Smith factor";
    EXPECT_EQ(rows[6][0], "toe 6");
    EXPECT_TRUE(rows[7].empty() || rows[7][0].empty()) << "an empty line before the totals";
    EXPECT_EQ(rows[8], (std::vector<std::string>{"quantity", "value", "unit"}));
    EXPECT_EQ(rows[9][0], "Ru total");
    EXPECT_NEAR(std::stod(rows[9][1]), 290e3 / (us ? dm::units::kip : dm::units::kN), 1e-3);
  }
}

}  // namespace
