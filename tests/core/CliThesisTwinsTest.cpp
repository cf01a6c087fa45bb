// The Chapter III study on synthetic twins through the CLI (issue #7 §4): the bundled data/twins files are what
// `deltamatch-cli twins` makes, and `batch` over all 21 twins recovers their capacity with the regression of
// predicted on true capacity r >= 0.97, 0.9 <= m <= 1.1 (the twins themselves: ThesisTwinsTest.cpp).

#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "BundledData.h"
#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "stats/LinearRegression.h"
#include "units/Units.h"

namespace {

using dm::test::bundledTwinSpecs;
using dm::test::twinStem;
using nlohmann::json;

class ThesisTwinsCli : public dm::test::CliTestFixture {};

TEST_F(ThesisTwinsCli, BundledTwinsAreWhatTheGeneratorMakes) {
  const auto r = cli("twins --thesis \"" + dm::test::sourcePath("data/thesis") + "\" --shear \"" +
                     dm::test::sourcePath("data/twins/shear_split.csv") + "\" --out \"" + m_dir.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const auto& s : bundledTwinSpecs()) {
    for (const std::string& f :
         {twinStem(s.dataSet) + ".csv", twinStem(s.dataSet) + ".truth.json", "models/" + twinStem(s.dataSet) + ".json"})
      EXPECT_TRUE(dm::test::slurp(m_dir / f) == dm::test::slurp(dm::test::sourcePath("data/twins/" + f)))
          << f << ": run data/twins/generate.sh";
  }
  EXPECT_TRUE(dm::test::slurp(m_dir / "twins.csv") == dm::test::slurp(dm::test::sourcePath("data/twins/twins.csv")));
  // The demonstration project lists the 21 records, relative to its folder, so it matches too.
  EXPECT_TRUE(dm::test::slurp(m_dir / "twins.dmproj") ==
              dm::test::slurp(dm::test::sourcePath("data/twins/twins.dmproj")));
}

// The twins are generated with the lumped-mass model at 300 elements (data/twins/README.md). Matched with
// the characteristics model (batch's default) the study has no inverse crime; matched with the lumped
// model at 40 masses it is the same model family at another resolution, kept and labelled as such.
class ThesisTwinsBatch : public dm::test::CliTestFixture, public ::testing::WithParamInterface<const char*> {};

TEST_P(ThesisTwinsBatch, BatchOverTheTwinsReproducesTheChapterIIIRegression) {
  const std::string pileModel = GetParam();
  std::printf("twins (generated: lumped, 300 elements) matched with --pile-model %s: %s\n", pileModel.c_str(),
              pileModel == "lumped" ? "same model family (40 masses)" : "other model (no inverse crime)");
  std::string args = "batch --jobs 2 --pile-model " + pileModel + " --json \"" + (m_dir / "batch.json").string() + "\"";
  const auto specs = bundledTwinSpecs();
  for (const auto& s : specs) args += " \"" + dm::test::sourcePath("data/twins/" + twinStem(s.dataSet) + ".csv") + "\"";
  const auto r = cli(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json out = json::parse(dm::test::slurp(m_dir / "batch.json"));
  const json& rows = out.at("capacity_by_blow");
  ASSERT_EQ(rows.size(), specs.size());

  Eigen::VectorXd truth(static_cast<Eigen::Index>(specs.size())), predicted(truth.size());
  int inRange = 0;
  std::printf("set  pile          R_o true  R_o pred  error    range (kip)      max D true/pred\n");
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const json t =
        json::parse(dm::test::slurp(dm::test::sourcePath("data/twins/" + twinStem(specs[i].dataSet) + ".truth.json")));
    const double x = t.at("capacity_N").get<double>();
    const double y = rows[i].at("capacity_N").get<double>();
    // Null where the fit stopped on its time limit (seen under the sanitizers, 10x slower).
    ASSERT_FALSE(rows[i].at("capacity_range_N").is_null()) << specs[i].dataSet << ": no range was searched";
    const double lo = rows[i].at("capacity_range_N")[0].get<double>(),
                 hi = rows[i].at("capacity_range_N")[1].get<double>();
    truth(static_cast<Eigen::Index>(i)) = x / dm::units::kip;
    predicted(static_cast<Eigen::Index>(i)) = y / dm::units::kip;
    inRange += (lo <= x && x <= hi) ? 1 : 0;
    std::printf("%-4s %-12s  %8.1f  %8.1f  %+6.1f%%  [%6.1f, %6.1f]  %6.1f / %6.1f\n", specs[i].dataSet.c_str(),
                specs[i].pileName.c_str(), x / dm::units::kip, y / dm::units::kip, 100.0 * (y - x) / x,
                lo / dm::units::kip, hi / dm::units::kip, t.at("max_damping_N").get<double>() / dm::units::kip,
                rows[i].at("max_damping_N").get<double>() / dm::units::kip);
  }
  const dm::LinearRegression fit(truth, predicted);
  std::printf("predicted = %.3f (+- %.3f) x true %+.1f (+- %.1f) kip, r = %.4f, n = %d; truth in range %d/%zu\n",
              fit.slope(), fit.sigmaSlope(), fit.intercept(), fit.sigmaIntercept(), fit.r(), fit.n(), inRange,
              specs.size());
  EXPECT_GE(fit.r(), 0.97);
  EXPECT_GE(fit.slope(), 0.9);
  EXPECT_LE(fit.slope(), 1.1);
}

INSTANTIATE_TEST_SUITE_P(PileModels, ThesisTwinsBatch, ::testing::Values("characteristics", "lumped"),
                         [](const ::testing::TestParamInfo<const char*>& p) { return std::string(p.param); });

}  // namespace
