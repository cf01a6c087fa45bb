// deltamatch-cli simulate --blows and match --rsa end to end (issue #18, section 1): a generated sequence of
// three blows on a short end-bearing pile (the generator's characteristics pile at 60 elements; matched with
// the matcher's default, characteristics at N = 10 on its own mesh: another model), blow 3 matched with RSA
// and the zero line through the blow's set (--zero-line final_set --set-mm, the set of the driving log).
// The JSON keys of the README, the residual toe force against the truth's, and the refusals.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "DropHammerModel.h"

namespace {

namespace fs = std::filesystem;
using dm::test::slurp;

class CliRsa : public dm::test::CliTestFixture {
 protected:
  //! Writes the 3-blow sequence (rec_b1..3.csv, truth_b1..3.json) into the test folder.
  void generate() {
    const nlohmann::json model = dm::test::dropHammerModel("RSA CLI end bearing", 1802, dm::test::concretePile12m(), 60,
                                                           {250.0, 1000.0, 5.0}, 5000.0, 0.6);
    std::ofstream(m_dir / "model.json") << model.dump(2);
    const auto r = cli("simulate \"" + (m_dir / "model.json").string() + "\" --out \"" + (m_dir / "rec.csv").string() +
                       "\" --truth \"" + (m_dir / "truth.json").string() + "\" --blows 3");
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
};

TEST_F(CliRsa, ASequenceIsMatchedFromItsResidualState) {
  generate();
  for (int b = 1; b <= 3; ++b) {
    ASSERT_TRUE(fs::exists(m_dir / ("rec_b" + std::to_string(b) + ".csv"))) << b;
    ASSERT_TRUE(fs::exists(m_dir / ("truth_b" + std::to_string(b) + ".json"))) << b;
  }
  const nlohmann::json t1 = nlohmann::json::parse(slurp(m_dir / "truth_b1.json"));
  const nlohmann::json t3 = nlohmann::json::parse(slurp(m_dir / "truth_b3.json"));
  // Blow 1 starts from an unstressed pile; blow 3 from the rest state of blow 2, which the truth holds.
  EXPECT_EQ(t1.at("residual").at("start").at("toe_N").get<double>(), 0.0);
  const double truthToe = t3.at("residual").at("start").at("toe_N").get<double>();
  EXPECT_GT(truthToe, 50e3);
  EXPECT_NEAR(t3.at("residual").at("start").at("toe_N").get<double>(),
              nlohmann::json::parse(slurp(m_dir / "truth_b2.json")).at("residual").at("end").at("toe_N").get<double>(),
              1e-6);
  const double set_mm = 1e3 * t3.at("final_top_displacement_m").get<double>();
  char setText[32];
  std::snprintf(setText, sizeof setText, "%.4f", set_mm);

  const fs::path out = m_dir / "b3.json";
  const auto r = cli("match \"" + (m_dir / "rec_b3.csv").string() +
                     "\" --rsa --time-limit-s 900 --embedment-m 12 --zero-line final_set --set-mm " + setText +
                     " --json \"" + out.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  ASSERT_TRUE(j.contains("rsa"));
  const nlohmann::json& a = j.at("rsa");
  for (const char* k : {"converged", "message", "matches", "iterations", "residual_element_N", "residual_toe_N",
                        "residual_skin_N", "rho_equivalent", "without", "with"})
    EXPECT_TRUE(a.contains(k)) << k;
  EXPECT_TRUE(a.at("converged").get<bool>()) << a.at("message");
  // At rest the skin holds the toe force: the residual forces sum to zero.
  const double toe = a.at("residual_toe_N").get<double>(), skin = a.at("residual_skin_N").get<double>();
  EXPECT_NEAR(toe + skin, 0.0, 1e-6 * std::fabs(toe) + 1.0);
  EXPECT_LT(std::fabs(toe - truthToe), 0.25 * truthToe) << toe << " vs the truth's " << truthToe;
  // The report's solution is the one with RSA; the one without is beside it.
  EXPECT_NEAR(j.at("toe_N").get<double>(), a.at("with").at("toe_N").get<double>(), 1e-6 * truthToe);
  std::printf("CLI RSA, blow 3: residual toe %.1f kN (truth %.1f); toe %.0f kN with, %.0f without (truth 1000)\n",
              toe / 1e3, truthToe / 1e3, a.at("with").at("toe_N").get<double>() / 1e3,
              a.at("without").at("toe_N").get<double>() / 1e3);
  // The stdout summary names RSA's outcome.
  EXPECT_NE(r.out.find("RSA"), std::string::npos) << r.out;
}

TEST_F(CliRsa, RefusesTheThesisRoutineAndTheResidualForceEffect) {
  const std::string rec = std::string(DM_SOURCE_DIR) + "/data/f60_mixed.csv";
  const auto thesis = cli("match \"" + rec + "\" --rsa --method thesis");
  EXPECT_EQ(thesis.exitCode, 2);
  EXPECT_NE(thesis.err.find("--rsa needs --method auto"), std::string::npos) << thesis.err;
  const auto effect = cli("match \"" + rec + "\" --rsa --effect residual_force:rho=0.3");
  EXPECT_EQ(effect.exitCode, 2);
  EXPECT_NE(effect.err.find("does not combine with --effect residual_force"), std::string::npos) << effect.err;
}

}  // namespace
