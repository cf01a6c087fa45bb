// deltamatch-cli stats: the documented JSON keys and values on the transcribed Table 3.4 with
// --exclude, skipped-row counting, and exit code 2 (naming file and line) on bad input.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "TestHelpers.h"

namespace {

namespace fs = std::filesystem;

class CliStats : public dm::test::CliTestFixture {};
using dm::test::CliResult;
using dm::test::slurp;

const std::string kTable34 = "\"" + dm::test::sourcePath("data/thesis/table_3_4.csv") + "\"";

// Wave analysis of Table 3.6: sets 1, 2, 4 have no wave analysis (empty cells -> skipped), 12 is
// excluded; the 20 remaining sets give the thesis's line R_d = 0.949 R_o - 11 (r = .94).
TEST_F(CliStats, WaveAnalysisJsonHasTheDocumentedKeysAndValues) {
  const fs::path json = m_dir / "fit.json";
  const CliResult r =
      cli("stats " + kTable34 + " --x wave_analysis_kip --y R_d_kip --exclude 12 --json \"" + json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j.size(), 7u) << j.dump();
  for (const char* k : {"n", "m", "b", "sigma_m", "sigma_b", "r", "skipped"})
    EXPECT_TRUE(j.contains(k)) << "missing key " << k;
  EXPECT_EQ(j["n"].get<int>(), 20);
  EXPECT_EQ(j["skipped"].get<int>(), 3);
  EXPECT_NEAR(j["m"].get<double>(), 0.949, 0.005);
  EXPECT_NEAR(j["b"].get<double>(), -11.0, 1.5);
  EXPECT_NEAR(j["r"].get<double>(), 0.94, 0.01);
  // SSE/(n-2) standard errors (see RegressionTest.cpp for the thesis's convention).
  EXPECT_NEAR(j["sigma_m"].get<double>(), 0.0781, 0.0005);
  EXPECT_NEAR(j["sigma_b"].get<double>(), 11.77, 0.01);
  EXPECT_NE(r.out.find("20 rows"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 skipped"), std::string::npos) << r.out;
}

// Phase IIA has a value for every set: excluding 1, 2, 4 and 12 explicitly gives the same 20 sets
// with nothing skipped.
TEST_F(CliStats, ExcludeListOfSeveralRows) {
  const fs::path json = m_dir / "fit.json";
  const CliResult r = cli("stats " + kTable34 + " --x phase_iia_kip --y R_d_kip --exclude \"1, 2,4,12\" --json \"" +
                          json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["n"].get<int>(), 20);
  EXPECT_EQ(j["skipped"].get<int>(), 0);
  EXPECT_NEAR(j["m"].get<double>(), 0.998, 0.01);
  EXPECT_NEAR(j["r"].get<double>(), 0.83, 0.01);
}

// --sigma n: the residual variance SSE/n reproduces the thesis's Phase III sigmas (0.108, 17 kip).
TEST_F(CliStats, SigmaNReproducesTheThesisConvention) {
  const fs::path json = m_dir / "fit.json";
  const CliResult r =
      cli("stats " + kTable34 + " --x phase_iii_kip --y R_d_kip --exclude 1,2,4,12 --sigma n --json \"" +
          json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_NEAR(j["m"].get<double>(), 0.867, 0.005);
  EXPECT_NEAR(j["sigma_m"].get<double>(), 0.108, 0.001);
  EXPECT_NEAR(j["sigma_b"].get<double>(), 17.0, 0.5);
  EXPECT_EQ(cli("stats " + kTable34 + " --x phase_iii_kip --y R_d_kip --sigma n-1").exitCode, 2);
}

TEST_F(CliStats, MissingColumnIsExit2WithFileAndLine) {
  const fs::path json = m_dir / "fit.json";
  const CliResult r = cli("stats " + kTable34 + " --x no_such_column --y R_d_kip --json \"" + json.string() + "\"");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("table_3_4.csv:3:"), std::string::npos) << r.err;  // the header line
  EXPECT_NE(r.err.find("no_such_column"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(json));
}

TEST_F(CliStats, BadInputIsExit2) {
  const fs::path bad = m_dir / "bad.csv";
  std::ofstream(bad) << "# comment\nid,x,y\na,1,2\nb,2,oops\nc,3,4\nd,4,5\n";
  CliResult r = cli("stats \"" + bad.string() + "\" --x x --y y");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.csv:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("oops"), std::string::npos) << r.err;

  r = cli("stats \"" + (m_dir / "missing.csv").string() + "\" --x x --y y");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing.csv"), std::string::npos) << r.err;

  r = cli("stats " + kTable34 + " --x phase_iia_kip --y R_d_kip --exclude 99");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("99"), std::string::npos) << r.err;

  const fs::path two = m_dir / "two.csv";
  std::ofstream(two) << "id,x,y\na,1,2\nb,2,\nc,3,4\n";
  r = cli("stats \"" + two.string() + "\" --x x --y y");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("at least 3"), std::string::npos) << r.err;
}

}  // namespace

namespace {

//! Width and height from a PNG's IHDR chunk (bytes 16-23, big-endian).
[[maybe_unused]] std::pair<int, int> pngSize(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be(16), be(20)};
}

// Figs. 3.50-3.52: the fit and the +-sigma lines drawn by the GUI's CorrelationView, off-screen.
TEST_F(CliStats, FigureIsWrittenInTheRequestedSizeAndFormat) {
  const fs::path png = m_dir / "fig.png", svg = m_dir / "fig.svg";
  const CliResult r = cli("stats " + kTable34 + " --x wave_analysis_kip --y R_d_kip --exclude 12 --figure \"" +
                          png.string() + "\" --size 640x480");
#ifdef DM_CLI_HAS_FIGURES
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(pngSize(slurp(png)), std::make_pair(640, 480));
  const CliResult s = cli("stats " + kTable34 + " --x wave_analysis_kip --y R_d_kip --figure \"" + svg.string() + "\"");
  ASSERT_EQ(s.exitCode, 0) << s.err;
  const std::string text = slurp(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("<path"), std::string::npos);
#else
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("without figures"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
#endif
  // Not a force column, a bad size, an unknown format: exit 2, nothing written.
  const fs::path bad = m_dir / "bad.png";
  EXPECT_EQ(cli("stats " + kTable34 + " --x data_set --y R_d_kip --figure \"" + bad.string() + "\"").exitCode, 2);
  EXPECT_EQ(cli("stats " + kTable34 + " --x wave_analysis_kip --y R_d_kip --figure \"" + bad.string() + "\" --size 10x")
                .exitCode,
            2);
  EXPECT_EQ(
      cli("stats " + kTable34 + " --x wave_analysis_kip --y R_d_kip --figure \"" + (m_dir / "x.gif").string() + "\"")
          .exitCode,
      2);
  EXPECT_FALSE(fs::exists(bad));
}

}  // namespace
