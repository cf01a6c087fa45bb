// deltamatch-cli match: the results table, uplift curve and extrema of issue #18 in the JSON, and the
// --results-csv export (header with units, SI and US), checked against the JSON's own elements_detail.

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "units/Units.h"

namespace {

namespace fs = std::filesystem;
class CliResultsTable : public dm::test::CliTestFixture {};
using dm::test::CliResult;
using dm::test::slurp;

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

//! The table's sums are shaft_N and toe_N, its figures those of elements_detail; the uplift test pulls
//! ratio x the static shaft; the extrema run from the gauges to the toe.
void expectOutputs(const nlohmann::json& j, double ratio, const std::string& method) {
  const nlohmann::json& table = j.at("results_table");
  const nlohmann::json& detail = j.at("elements_detail");
  ASSERT_EQ(table.at("elements").size(), detail.size()) << method;
  const double total = j["shear_total_N"].get<double>();
  double sum = 0.0;
  for (std::size_t e = 0; e < detail.size(); ++e) {
    const nlohmann::json& r = table["elements"][e];
    EXPECT_EQ(r["index"], detail[e]["index"]);
    EXPECT_DOUBLE_EQ(r["depth_m"].get<double>(), detail[e]["depth_m"].get<double>());
    EXPECT_DOUBLE_EQ(r["depth_top_m"].get<double>(), detail[e]["depth_top_m"].get<double>());
    EXPECT_DOUBLE_EQ(r["Ru_N"].get<double>(), detail[e]["S0_N"].get<double>());
    EXPECT_DOUBLE_EQ(r["quake_m"].get<double>(), detail[e]["quake_m"].get<double>());
    EXPECT_DOUBLE_EQ(r["damping_Nspm"].get<double>(), detail[e]["damping_Nspm"].get<double>());
    sum += detail[e]["S0_N"].get<double>();
    EXPECT_NEAR(r["sum_Ru_N"].get<double>(), sum, 1e-9 * total);
    const bool toe = e + 1 == detail.size();
    EXPECT_NEAR(r["pile_force_N"].get<double>(), toe ? detail[e]["S0_N"].get<double>() : total - sum, 1e-9 * total);
    if (detail[e]["S0_N"].get<double>() > 0.0) {
      EXPECT_NEAR(r["smith_damping_spm"].get<double>(),
                  detail[e]["damping_Nspm"].get<double>() / detail[e]["S0_N"].get<double>(), 1e-12);
    }
  }
  const nlohmann::json& t = table["totals"];
  EXPECT_NEAR(t["Rs_N"].get<double>(), j["shaft_N"].get<double>(), 1e-9 * total) << method;
  EXPECT_NEAR(t["Rb_N"].get<double>(), j["toe_N"].get<double>(), 1e-9 * total) << method;
  EXPECT_NEAR(t["Ru_N"].get<double>(), total, 1e-9 * total);
  double dampingSum = 0.0;
  for (const nlohmann::json& e : detail) dampingSum += e["damping_Nspm"].get<double>();
  EXPECT_NEAR(t["case_damping_total"].get<double>(), dampingSum / j["impedance_Nspm"].get<double>(), 1e-12);
  EXPECT_DOUBLE_EQ(t["max_displacement_m"].get<double>(), j["max_top_displacement_m"].get<double>());

  // Uplift: all of the static skin (with its S_p share) times the ratio; toe curve beside it.
  ASSERT_GE(j["uplift_curve"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["tension_ratio"].get<double>(), ratio);
  EXPECT_NEAR(j["uplift_curve"].back()[0].get<double>(), ratio * j["shaft_capacity_N"].get<double>(),
              1e-6 * j["shaft_capacity_N"].get<double>())
      << method;
  EXPECT_EQ(j["uplift_toe_curve"].size(), j["uplift_curve"].size());
  ASSERT_EQ(j["static_toe_curve"].size(), j["static_curve"].size());
  const nlohmann::json& lastTop = j["static_curve"].back();
  const nlohmann::json& lastToe = j["static_toe_curve"].back();
  EXPECT_DOUBLE_EQ(lastToe[0].get<double>(), lastTop[0].get<double>());
  EXPECT_LT(lastToe[1].get<double>(), lastTop[1].get<double>()) << "the toe moves less than the top (shortening)";

  // Extrema from the gauges (depth 0) to the toe (L), the energy past the gauges the largest.
  const nlohmann::json& x = j.at("extrema");
  ASSERT_GE(x.size(), 11u);
  EXPECT_DOUBLE_EQ(x.front()["depth_m"].get<double>(), 0.0);
  EXPECT_NEAR(x.back()["depth_m"].get<double>(), detail.back()["depth_m"].get<double>(), 1e-9);
  for (const char* k : {"depth_m", "max_compression_N", "max_tension_N", "max_compression_Pa", "max_tension_Pa",
                        "max_velocity_mps", "max_displacement_m", "max_energy_J"})
    EXPECT_TRUE(x[3].contains(k)) << k;
  EXPECT_GT(x.front()["max_energy_J"].get<double>(), 0.0);
  EXPECT_NEAR(j["extrema_peaks"]["energy_J"]["value"].get<double>(), x.front()["max_energy_J"].get<double>(),
              0.05 * x.front()["max_energy_J"].get<double>())
      << "energy is transferred down and taken by the soil";
}

TEST_F(CliResultsTable, JsonAndCsvCarryTheResultsTableUpliftAndExtremaForBothMethods) {
  struct Run {
    const char* method;
    const char* units;
    double ratio;
  };
  for (const Run run : {Run{"auto", "si", 0.7}, Run{"thesis", "us", 1.0}}) {
    const std::string method = run.method;
    const fs::path json = m_dir / (method + ".json"), csv = m_dir / (method + ".csv");
    const CliResult r = cli("match \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" --method " + method +
                            " --json \"" + json.string() + "\" --results-csv \"" + csv.string() + "\" --units " +
                            run.units + " --perimeter-m 0.4 --tension-ratio " + std::to_string(run.ratio));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + csv.string()), std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(slurp(json));
    expectOutputs(j, run.ratio, method);

    const bool us = std::string(run.units) == "us";
    const auto rows = csvRows(slurp(csv));
    const nlohmann::json& table = j["results_table"]["elements"];
    ASSERT_GE(rows.size(), table.size() + 3);
    EXPECT_EQ(rows[0][0], "element [-]");
    EXPECT_EQ(rows[0][3], us ? "Ru [kip]" : "Ru [kN]");
    EXPECT_EQ(rows[0][7], us ? "unit_resistance [ksf]" : "unit_resistance [kPa]");
    EXPECT_EQ(rows[0][9], us ? "quake [in]" : "quake [mm]");
    const double force = us ? dm::units::kip : dm::units::kN;
    const double small = us ? dm::units::inch : 1e-3;
    for (std::size_t e = 0; e < table.size(); ++e) {
      const auto& c = rows[e + 1];
      ASSERT_EQ(c.size(), rows[0].size()) << method << " row " << e + 1;
      const double ru = table[e]["Ru_N"].get<double>() / force;
      EXPECT_NEAR(std::stod(c[3]), ru, 1e-5 * ru + 1e-9) << method;
      const double q = table[e]["quake_m"].get<double>() / small;
      EXPECT_NEAR(std::stod(c[9]), q, 1e-5 * q + 1e-9) << method;
      if (e > 0 && e + 1 < table.size() && table[e]["Ru_N"].get<double>() > 0.0) {
        // per shaft area = per length / perimeter (0.4 m)
        const double perArea = table[e]["unit_resistance_Npm"].get<double>() / 0.4;
        EXPECT_NEAR(table[e]["unit_resistance_Pa"].get<double>(), perArea, 1e-9 * perArea);
        const double shown = perArea / (us ? dm::units::kip / (dm::units::ft * dm::units::ft) : 1e3);
        EXPECT_NEAR(std::stod(c[7]), shown, 1e-5 * shown) << method;
      }
    }
  }
}

}  // namespace
