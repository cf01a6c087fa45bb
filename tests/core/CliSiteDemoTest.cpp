// The demonstration site (data/site) is what `deltamatch-cli site demo` makes: the driving logs and the truth
// byte for byte, every stored record byte for byte, and every stored result to 1e-6 (the matcher's last digits
// may differ between compilers; the generator's may not, as for the thesis twins). Also: the matched
// capacities are near the truth and the restrikes show their set-up.

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "site/SetupAnalysis.h"
#include "site/SiteDatabase.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class CliSiteDemo : public dm::test::CliTestFixture {};

TEST_F(CliSiteDemo, BundledSiteIsWhatTheGeneratorMakes) {
  const auto r = cli("site demo \"" + m_dir.string() + "\" --seed 19");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const fs::path bundled = dm::test::sourcePath("data/site");
  EXPECT_TRUE(dm::test::slurp(m_dir / "truth.json") == dm::test::slurp(bundled / "truth.json"))
      << "truth.json: run data/site/generate.sh";
  const json truth = json::parse(dm::test::slurp(bundled / "truth.json"));
  ASSERT_EQ(truth.at("piles").size(), 12U);
  for (const json& p : truth.at("piles")) {
    const std::string log = "logs/" + p.at("pile").get<std::string>() + ".csv";
    EXPECT_TRUE(dm::test::slurp(m_dir / log) == dm::test::slurp(bundled / log)) << log;
  }
  const dm::SiteDatabase made = dm::SiteDatabase::open((m_dir / "demo.dmsite").string());
  const dm::SiteDatabase kept = dm::SiteDatabase::open((bundled / "demo.dmsite").string());
  const auto piles = made.listPiles();
  const auto keptPiles = kept.listPiles();
  ASSERT_EQ(piles.size(), keptPiles.size());
  int blows = 0;
  for (std::size_t i = 0; i < piles.size(); ++i) {
    const auto& a = piles[i];
    const auto& b = keptPiles[i];
    ASSERT_EQ(a.name, b.name);
    EXPECT_EQ(a.blowCount, b.blowCount);
    const auto ea = made.events(a.id), eb = kept.events(b.id);
    ASSERT_EQ(ea.size(), eb.size()) << a.name;
    for (std::size_t e = 0; e < ea.size(); ++e) {
      const auto ra = made.blowResults(ea[e].id), rb = kept.blowResults(eb[e].id);
      ASSERT_EQ(ra.size(), rb.size()) << a.name;
      for (std::size_t k = 0; k < ra.size(); ++k, ++blows) {
        EXPECT_EQ(ra[k].number, rb[k].number);
        EXPECT_EQ(ra[k].depth_m, rb[k].depth_m);
        EXPECT_TRUE(made.recordText(ra[k].blowId) == kept.recordText(rb[k].blowId)) << a.name << " " << ra[k].number;
        EXPECT_NEAR(ra[k].result.capacity_N, rb[k].result.capacity_N, 1e-6 * rb[k].result.capacity_N);
        EXPECT_NEAR(ra[k].result.toe_N, rb[k].result.toe_N, 1e-6 * rb[k].result.capacity_N);
      }
    }
  }
  EXPECT_EQ(blows, 12 * 6);
}

// The matched site against its truth: every R_o within 20 % of the generated one, and the matched setup
// factor of each pile within 0.2 of the true one (the matcher sees only the records). Bounds set above what
// the committed site shows (worst R_o error 14.5 %, worst setup factor error 0.16, pile P11).
TEST_F(CliSiteDemo, MatchedCapacitiesFollowTheTruth) {
  const fs::path bundled = dm::test::sourcePath("data/site");
  const json truth = json::parse(dm::test::slurp(bundled / "truth.json"));
  const dm::SiteDatabase db = dm::SiteDatabase::open((bundled / "demo.dmsite").string());
  double worst = 0.0;
  for (const json& p : truth.at("piles")) {
    const std::int64_t pileId = *db.findPile(p.at("pile").get<std::string>());
    const auto events = db.eventResults(pileId);
    ASSERT_EQ(events.size(), 2U);
    for (std::size_t e = 0; e < 2; ++e) {
      const json& blowsTruth = p.at(e == 0 ? "eod" : "restrike").at("blows");
      const auto matched = db.blowResults(events[e].event.id);
      ASSERT_EQ(matched.size(), blowsTruth.size());
      for (std::size_t k = 0; k < matched.size(); ++k) {
        const double t = blowsTruth[k].at("capacity_N").get<double>();
        const double err = (matched[k].result.capacity_N - t) / t;
        worst = std::max(worst, std::abs(err));
        EXPECT_LT(std::abs(err), 0.20) << p.at("pile") << " " << (e == 0 ? "eod" : "restrike") << " blow "
                                       << matched[k].number;
        EXPECT_NEAR(*matched[k].depth_m, blowsTruth[k].at("depth_m").get<double>(), 1e-9);
      }
    }
    const dm::SetupAnalysis setup(events);
    const json& eodLast = p.at("eod").at("blows").back();
    const double trueFactor =
        p.at("restrike").at("blows").front().at("capacity_N").get<double>() / eodLast.at("capacity_N").get<double>();
    ASSERT_TRUE(setup.setupFactor());
    EXPECT_NEAR(*setup.setupFactor(), trueFactor, 0.2) << p.at("pile");
  }
  std::printf("demo site: worst R_o error %.1f %%\n", 100.0 * worst);
}

}  // namespace
