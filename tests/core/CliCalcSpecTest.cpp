// `deltamatch-cli calc` rendered from the calculator specs (core/calc/CalculatorSpec): every sub-command
// offers exactly its spec's inputs as options, and an input left out takes the spec's default.

#include <cstdio>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "calc/CalculatorSpec.h"
#include "calc/PileFrequencies.h"
#include "units/DisplayUnit.h"

namespace {

namespace fs = std::filesystem;
using dm::CalculatorSpec;
using dm::test::CliResult;

class CliCalcSpec : public dm::test::CliTestFixture {};

//! The option names ("--length") of a CLI11 help text, and the help text of each (CLI11 puts it on the next
//! line when the option's name and type fill the first column).
std::map<std::string, std::string> helpOptions(const std::string& help) {
  std::map<std::string, std::string> options;
  const std::regex option(R"(^\s+(?:-h,)?(--[a-z0-9-]+)\b)");
  std::istringstream lines(help);
  std::string line, last;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_search(line, m, option)) {
      last = m[1].str();
      options[last] = line;
    } else if (!last.empty() && !line.empty() && line.front() == ' ') {
      options[last] += line;
    } else {
      last.clear();
    }
  }
  return options;
}

TEST_F(CliCalcSpec, EveryCalculatorOffersExactlyItsSpecInputs) {
  for (const auto& spec : CalculatorSpec::all()) {
    const CliResult r = cli("calc " + spec.id() + " --help");
    ASSERT_EQ(r.exitCode, 0) << spec.id() << ": " << r.err;
    const auto options = helpOptions(r.out);
    std::set<std::string> offered, expected{"--help", "--units", "--json"};
    for (const auto& entry : options) offered.insert(entry.first);
    for (const auto& in : spec.inputs()) expected.insert("--" + in.key);
    EXPECT_EQ(offered, expected) << spec.id() << " help:\n" << r.out;
    EXPECT_NE(r.out.find(spec.heading()), std::string::npos) << r.out;
    for (const auto& in : spec.inputs()) {
      const auto it = options.find("--" + in.key);
      if (it == options.end()) continue;
      const std::string& line = it->second;
      EXPECT_NE(line.find(in.label), std::string::npos) << line;
      // Required inputs are required by the parser, except where a record can give them (stresses RECORD).
      const bool fromRecord = spec.id() == "stresses";
      EXPECT_EQ(line.find("REQUIRED") != std::string::npos, in.required && !fromRecord) << line;
      // The unit of both systems, and the default in both, taken from the spec.
      const auto unit = dm::units::DisplayUnit::of(in.quantity);
      if (*unit.siLabel != '\0') {
        EXPECT_NE(line.find(std::string("[") + unit.siLabel + " | " + unit.usLabel + "]"), std::string::npos) << line;
      }
      if (in.defaultSi) {
        char text[64];
        std::snprintf(text, sizeof(text), "default %.6g", *in.defaultSi / unit.siFactor);
        EXPECT_NE(line.find(text), std::string::npos) << line;
        std::snprintf(text, sizeof(text), "| %.6g", *in.defaultSi / unit.usFactor);
        EXPECT_NE(line.find(text), std::string::npos) << line;
      }
    }
  }
}

TEST_F(CliCalcSpec, FrequenciesUseTheSpecDefaults) {
  // SI inputs in base units but kN: L = 20 m, c = 5,000 m/s, R_u = 900 kN, A = 0.01 m^2; q and rho left out.
  const fs::path json = m_dir / "f.json";
  const CliResult r =
      cli("calc frequencies --length 20 --wave-speed 5000 --capacity 900 --area 0.01 --json \"" + json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(json));
  const CalculatorSpec& spec = CalculatorSpec::byId("frequencies");
  const double quake = *spec.input("quake")->defaultSi, density = *spec.input("density")->defaultSi;
  EXPECT_DOUBLE_EQ(j.at("k_s_Npm").get<double>(), dm::soilStiffness(900e3, quake));
  EXPECT_DOUBLE_EQ(j.at("f2_Hz").get<double>(), dm::soilPileFrequency(900e3, quake, 0.01, 20.0, density));
}

TEST_F(CliCalcSpec, StressesFromOptionsOrFromARecordButNotBoth) {
  // The dialog's inputs work on the command line too: (4.11) from A and Delta(t_m + 2L/c) alone.
  const fs::path json = m_dir / "s.json";
  const CliResult r = cli("calc stresses --area 0.01 --delta-2l 400 --json \"" + json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(json));
  EXPECT_DOUBLE_EQ(j.at("toe_stress_bound_Pa").get<double>(), 400e3 / (2.0 * 0.01));
  EXPECT_FALSE(j.contains("max_stress_4_12_Pa"));
  // Missing inputs are named by their option.
  const CliResult missing = cli("calc stresses --area 0.01");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("--delta-2l is required"), std::string::npos) << missing.err;
  // A record gives every input but the depth: giving one of them as well is refused.
  const std::string rec = dm::test::sourcePath("data/f60_mixed.csv");
  const CliResult both = cli("calc stresses \"" + rec + "\" --depth 9 --area 0.01");
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_NE(both.err.find("--area comes from RECORD"), std::string::npos) << both.err;
  EXPECT_EQ(cli("calc stresses \"" + rec + "\"").exitCode, 2);  // no depth
}

}  // namespace
