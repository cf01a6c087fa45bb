// deltamatch-cli info: human summary, --json keys and values, and exit code 2 with file:line on bad input.

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
#include "record/RecordWriter.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exitCode = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CliInfo : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = dm::test::tempRoot() /
            ("dm_cli_info_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }

  CliRun info(const std::string& args) const {
    const fs::path out = m_dir / "stdout.txt";
    const fs::path err = m_dir / "stderr.txt";
    const std::string cmd =
        std::string("\"") + DM_CLI_PATH + "\" info " + args + " >\"" + out.string() + "\" 2>\"" + err.string() + "\"";
    const int rc = std::system(cmd.c_str());
    CliRun r;
    r.exitCode = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  fs::path m_dir;
};

//! Noise-free blow: precompression ramp to 100 kN, impact at 8.05 ms with a half-cosine rise to 1 MN
//! over 0.8 ms, velocity F / Z; two force channels and one accelerometer.
dm::Record goodRecord() {
  const double pi = 3.14159265358979323846;
  dm::Record r;
  r.name = "cli test blow";
  r.pile = dm::PileModel::uniform(15.0, 0.01, 2.07e11, 7850.0);
  const double z = r.pile.impedanceAtTop();
  const int n = 400;
  const double dt = 1e-4;
  r.time_s = Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) * dt);
  Eigen::VectorXd f(n), a(n);
  for (int i = 0; i < n; ++i) {
    const double tau = r.time_s(i) - 8.05e-3;
    const double pulse = tau <= 0       ? 0.0
                         : tau < 0.8e-3 ? 0.5e6 * (1 - std::cos(pi * tau / 0.8e-3))
                                        : 1e6 * std::exp(-(tau - 0.8e-3) / 2e-3);
    const double rate = tau <= 0       ? 0.0
                        : tau < 0.8e-3 ? 0.5e6 * pi / 0.8e-3 * std::sin(pi * tau / 0.8e-3)
                                       : -pulse / 2e-3;
    f(i) = 1e5 * std::clamp(r.time_s(i) / 8.05e-3, 0.0, 1.0) + pulse;
    a(i) = rate / z;
  }
  r.force_N = {f, f};
  r.motion = {a};
  return r;
}

TEST_F(CliInfo, GoodRecordPrintsSummaryAndWritesJson) {
  const dm::Record rec = goodRecord();
  const fs::path file = m_dir / "good_us.csv";
  dm::RecordWriter(dm::units::System::US).writeFile(rec, file.string());
  const fs::path json = m_dir / "info.json";
  const CliRun r = info("\"" + file.string() + "\" --json \"" + json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* label : {"channels", "sampling", "impact", "S_p", "t_m", "max F", "max v", "2L/c", "EA/c"})
    EXPECT_NE(r.out.find(label), std::string::npos) << label << " missing in:\n" << r.out;
  EXPECT_NE(r.out.find("2 force, 1 acceleration"), std::string::npos) << r.out;

  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j.size(), 10u) << j.dump();  // 9 summary keys and the PDA "quantities" (issue #15)
  EXPECT_NEAR(j.at("quantities").at("FMX_N").get<double>(),
              j.at("max_force_N").get<double>() + j.at("precompression_N").get<double>(), 1e-6);
  EXPECT_EQ(j.at("channels").at("force").get<int>(), 2);
  EXPECT_EQ(j.at("channels").at("motion").get<int>(), 1);
  EXPECT_EQ(j.at("channels").at("motion_kind").get<std::string>(), "acceleration");
  EXPECT_NEAR(j.at("sampling_hz").get<double>(), 1e4, 1e-6);
  EXPECT_NEAR(j.at("impact_time_s").get<double>(), 8.05e-3, 0.2e-3);
  EXPECT_NEAR(j.at("precompression_N").get<double>(), 1e5, 2e3);
  EXPECT_NEAR(j.at("t_max_velocity_s").get<double>(), 8.85e-3 - j.at("impact_time_s").get<double>(), 1.01e-4);
  EXPECT_NEAR(j.at("max_force_N").get<double>(), 1e6, 2e4);  // sampled peak, as for the velocity
  // The velocity peak (8.85 ms) falls between samples: the sampled maximum is about 1 % low.
  const double vPeak = 1e6 / rec.pile.impedanceAtTop();
  EXPECT_NEAR(j.at("max_velocity_mps").get<double>(), vPeak, 0.02 * vPeak);
  EXPECT_TRUE(dm::test::relClose(j.at("two_L_over_c_s").get<double>(), 2.0 * rec.pile.travelTime(), 1e-12));
  EXPECT_TRUE(dm::test::relClose(j.at("impedance_Nspm").get<double>(), rec.pile.impedanceAtTop(), 1e-12));
}

TEST_F(CliInfo, BadRecordsExitTwoNamingFileAndLine) {
  const fs::path dir = dm::test::sourcePath("tests/data/bad/record");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    // Documented successful parses (UTF-8 BOM, CRLF; tests/data/bad/record/README.md).
    if (e.path().filename().string().find("_ok.") != std::string::npos) continue;
    const std::string path = e.path().string();
    SCOPED_TRACE(path);
    std::string expected;
    int line = -1;
    try {
      (void)dm::RecordReader().readFile(path);
    } catch (const dm::RecordError& err) {
      expected = err.what();
      line = err.line();
    }
    ASSERT_FALSE(expected.empty()) << "bad file reads without error";
    const CliRun r = info("\"" + path + "\" --json \"" + (m_dir / "x.json").string() + "\"");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    if (line > 0) {
      EXPECT_NE(r.err.find(path + ":" + std::to_string(line) + ": "), std::string::npos) << r.err;
    }
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(m_dir / "x.json"));
    ++files;
  }
  EXPECT_GE(files, 10);
}

TEST_F(CliInfo, MissingFileAndNoImpactExitTwo) {
  const CliRun missing = info("\"" + (m_dir / "nope.csv").string() + "\"");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("nope.csv: cannot open file"), std::string::npos) << missing.err;

  dm::Record flat = goodRecord();
  flat.force_N = {Eigen::VectorXd::Constant(flat.sampleCount(), 1e3)};
  const fs::path file = m_dir / "flat.csv";
  dm::RecordWriter().writeFile(flat, file.string());
  const CliRun r = info("\"" + file.string() + "\"");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no impact found"), std::string::npos) << r.err;
}

}  // namespace
