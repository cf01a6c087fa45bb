// deltamatch-cli batch --manifest with site: rows and merge --site (issue #19, cluster-ready batch): a site: row
// is matched as `site match` and the record file match it, a bad reference fails its row naming the manifest
// line, the site is only read by the shards, and merge --site stores each result once (a repeated merge
// replaces it), where `site summary` and `site export-csv` show it; record-file rows are refused, storing
// nothing. On the demonstration site, site: rows give the capacities `site match` stored.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "site/SiteDatabase.h"
#include "stats/CsvTable.h"

namespace {

namespace fs = std::filesystem;
using dm::test::CliResult;
using dm::test::slurp;

class CliBatchSite : public dm::test::CliTestFixture {
 protected:
  static std::string q(const fs::path& p) { return "\"" + p.string() + "\""; }
  [[nodiscard]] fs::path sitePath() const { return m_dir / "s.dmsite"; }
  [[nodiscard]] std::string record() const { return dm::test::sourcePath("data/steel10_toe.csv"); }
  // Site s.dmsite: pile P1, end of drive on 2026-05-02 with blows 1 and 2, both the bundled steel10_toe record.
  void makeSite() {
    ASSERT_EQ(cli("site create " + q(sitePath()) + " --name batch").exitCode, 0);
    const CliResult r = cli("site add-blows " + q(sitePath()) + " --pile P1 --event eod --date 2026-05-02 " +
                            q(record()) + " " + q(record()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  fs::path writeManifest(const std::string& name, const std::vector<std::string>& rows) const {
    const fs::path p = m_dir / name;
    std::ofstream out(p);
    out << "record,method,elements\n";
    for (const std::string& r : rows) out << r << "\n";
    return p;
  }
  [[nodiscard]] nlohmann::json rowFile(const fs::path& out, int row) const {
    const std::string digits = std::to_string(row);
    return nlohmann::json::parse(slurp(out / ("row-" + std::string(6 - digits.size(), '0') + digits + ".json")));
  }
  [[nodiscard]] std::size_t solutionCount(int blow) const {
    const dm::SiteDatabase db = dm::SiteDatabase::openReadOnly(sitePath().string());
    return db.solutionIds(*db.findBlow(db.findEvent("P1", dm::SiteEventKind::EndOfDrive), blow)).size();
  }
  static constexpr const char* kQuick = " --method thesis --elements 3";
};

TEST_F(CliBatchSite, SiteRowsMatchAsSiteMatchAndTheRecordFile) {
  makeSite();
  const std::string file = fs::relative(record(), m_dir).string();
  const fs::path manifest =
      writeManifest("blows.csv", {"site:s.dmsite#P1/eod/1,,", "site:s.dmsite#P1/eod@2026-05-02/2,,", file + ",,"});
  const fs::path out = m_dir / "out";
  const CliResult r = cli("batch --manifest " + q(manifest) + " --out " + q(out) + " --jobs 2" + kQuick);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("matched 3, skipped 0"), std::string::npos) << r.out;
  const nlohmann::json s1 = rowFile(out, 0), s2 = rowFile(out, 1), f = rowFile(out, 2);
  const double fileCapacity = f.at("result").at("capacity_N").get<double>();
  ASSERT_GT(fileCapacity, 0.0);
  EXPECT_NEAR(s1.at("result").at("capacity_N").get<double>(), fileCapacity, 1e-9 * fileCapacity);
  EXPECT_NEAR(s2.at("result").at("capacity_N").get<double>(), fileCapacity, 1e-9 * fileCapacity);
  EXPECT_EQ(s1.at("result").at("elements_detail").size(), 3u);
  EXPECT_EQ(s1.at("record"), sitePath().lexically_normal().string());
  EXPECT_EQ(s1.at("site").at("pile"), "P1");
  EXPECT_EQ(s1.at("site").at("blow"), 1);
  EXPECT_EQ(s2.at("site").at("date"), "2026-05-02");
  EXPECT_EQ(s1.at("site").at("solution").at("name"), "thesis (batch)");
  EXPECT_FALSE(f.contains("site"));
  // The shard only read the site: the blows still have no solution.
  EXPECT_EQ(solutionCount(1), 0u);
  // --resume skips the finished site rows.
  const CliResult again = cli("batch --manifest " + q(manifest) + " --out " + q(out) + " --resume" + kQuick);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.out.find("matched 0, skipped 3"), std::string::npos) << again.out;

  // `site match` of the same blow, with the same method and elements, stores the same R_o.
  const CliResult m = cli("site match " + q(sitePath()) + " --pile P1 --event eod --every 2" + kQuick);
  ASSERT_EQ(m.exitCode, 0) << m.err;
  const dm::SiteDatabase db = dm::SiteDatabase::openReadOnly(sitePath().string());
  const std::vector<dm::SiteBlowResult> stored = db.blowResults(db.findEvent("P1", dm::SiteEventKind::EndOfDrive));
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].number, 1);
  EXPECT_NEAR(stored[0].result.capacity_N, s1.at("result").at("capacity_N").get<double>(), 1e-9 * fileCapacity);
}

TEST_F(CliBatchSite, BadSiteReferencesFailTheirRowsNamingTheManifestLine) {
  makeSite();
  const fs::path manifest = writeManifest(
      "refs.csv", {"site:none.dmsite#P1/eod/1,,", "site:s.dmsite#P9/eod/1,,", "site:s.dmsite#P1/restrike/1,,",
                   "site:s.dmsite#P1/eod/9,,", "site:s.dmsite#P1/eod/2,,"});
  const fs::path out = m_dir / "out";
  const CliResult r = cli("batch --manifest " + q(manifest) + " --out " + q(out) + kQuick);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("row(s) 0, 1, 2, 3 could not be matched"), std::string::npos) << r.err;
  const std::vector<std::string> problems = {
      (m_dir / "none.dmsite").string() + ": no such site file", "s.dmsite: no pile \"P9\"",
      "s.dmsite: pile \"P1\" has no restrike event",
      "s.dmsite: pile P1, eod blow 9: no such blow (the event has 2 blows, numbered 1 to 2)"};
  for (int row = 0; row < 4; ++row) {
    const nlohmann::json j = rowFile(out, row);
    ASSERT_TRUE(j.contains("error")) << j.dump();
    EXPECT_FALSE(j.contains("result"));
    const std::string error = j["error"].get<std::string>();
    const std::string where = manifest.string() + ":" + std::to_string(row + 2) + ": row " + std::to_string(row) +
                              ": '" + j["manifest_row"]["record"].get<std::string>() + "': ";
    EXPECT_EQ(error.find(where), 0u) << error;
    EXPECT_NE(error.find(problems[static_cast<std::size_t>(row)]), std::string::npos) << error;
  }
  EXPECT_TRUE(rowFile(out, 4).contains("result"));
  EXPECT_FALSE(fs::exists(m_dir / "none.dmsite"));  // a missing site is not made by the shard
}

TEST_F(CliBatchSite, MergeSiteStoresEachResultOnceWhereSummaryAndExportShowIt) {
  makeSite();
  const fs::path manifest = writeManifest("blows.csv", {"site:s.dmsite#P1/eod/1,,", "site:s.dmsite#P1/eod/2,,"});
  const fs::path out = m_dir / "out";
  ASSERT_EQ(cli("batch --manifest " + q(manifest) + " --out " + q(out) + kQuick).exitCode, 0);
  const double capacity = rowFile(out, 1).at("result").at("capacity_N").get<double>();

  const fs::path merged = m_dir / "merged.json";
  CliResult r =
      cli("merge " + q(out) + " --manifest " + q(manifest) + " --site " + q(sitePath()) + " --json " + q(merged));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("stored 2 results in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(0 earlier batch results replaced)"), std::string::npos) << r.out;
  EXPECT_EQ(nlohmann::json::parse(slurp(merged))["rows"].size(), 2u);
  EXPECT_EQ(solutionCount(1), 1u);
  EXPECT_EQ(solutionCount(2), 1u);
  {
    const dm::SiteDatabase db = dm::SiteDatabase::openReadOnly(sitePath().string());
    const std::vector<dm::SiteBlowResult> stored = db.blowResults(db.findEvent("P1", dm::SiteEventKind::EndOfDrive));
    ASSERT_EQ(stored.size(), 2u);
    EXPECT_NEAR(stored[1].result.capacity_N, capacity, 1e-9 * capacity);
    EXPECT_EQ(db.loadBlow(stored[1].blowId).blow.solutions.at(0).name, "thesis (batch)");
  }

  // site summary and export-csv show it (the end of drive's representative blow).
  r = cli("site summary " + q(sitePath()) + " --json " + q(m_dir / "summary.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(m_dir / "summary.json"));
  ASSERT_EQ(summary["piles"].size(), 1u);
  EXPECT_EQ(summary["piles"][0]["pile"], "P1");
  EXPECT_EQ(summary["piles"][0]["event"], "eod");
  EXPECT_NEAR(summary["piles"][0]["capacity_N"].get<double>(), capacity, 1e-9 * capacity);
  ASSERT_EQ(cli("site export-csv " + q(sitePath()) + " --out " + q(m_dir / "site.csv")).exitCode, 0);
  const dm::CsvTable csv = dm::CsvTable::readFile((m_dir / "site.csv").string());
  ASSERT_EQ(csv.rowCount(), 1);
  EXPECT_EQ(csv.cell(0, 0), "P1");
  EXPECT_NEAR(*csv.number(0, *csv.columnIndex("capacity_kN")) * 1e3, capacity, 1e-9 * capacity);

  // A repeated merge (as after a kill, or by mistake) replaces the batch results: no copies.
  r = cli("merge " + q(out) + " --site " + q(sitePath()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("stored 2 results in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(2 earlier batch results replaced)"), std::string::npos) << r.out;
  EXPECT_EQ(solutionCount(1), 1u);
  EXPECT_EQ(solutionCount(2), 1u);

  // A record-file row cannot go into the site: the merge refuses it and stores nothing at all.
  const fs::path mixed =
      writeManifest("mixed.csv", {"site:s.dmsite#P1/eod/1,,", fs::relative(record(), m_dir).string() + ",,"});
  const fs::path out2 = m_dir / "out2";
  ASSERT_EQ(cli("batch --manifest " + q(mixed) + " --out " + q(out2) + kQuick).exitCode, 0);
  r = cli("merge " + q(out2) + " --site " + q(sitePath()));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("nothing stored: row 1 (manifest line 3): '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is a record file, not a site: row"), std::string::npos) << r.err;
  EXPECT_EQ(solutionCount(1), 1u);
  EXPECT_EQ(solutionCount(2), 1u);
  // `site match` after the merge adds its own preferred solution; the blow still reads (one preferred: the
  // newest), and the merged one is kept.
  r = cli("site match " + q(sitePath()) + " --pile P1 --event eod --every 2" + kQuick);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(solutionCount(1), 2u);
  r = cli("site export " + q(sitePath()) + " --pile P1 --event eod --out " + q(m_dir / "p1.dmproj"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  // merge needs somewhere to write.
  r = cli("merge " + q(out));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--json OUT, --site FILE.dmsite or both"), std::string::npos) << r.err;
}

// The site merge checks that the blow it stores on is the one the shard matched: a blow of the same number with
// another record (a site rebuilt since) is refused.
TEST_F(CliBatchSite, MergeSiteRefusesABlowWhoseRecordChanged) {
  makeSite();
  const fs::path manifest = writeManifest("blows.csv", {"site:s.dmsite#P1/eod/1,,"});
  const fs::path out = m_dir / "out";
  ASSERT_EQ(cli("batch --manifest " + q(manifest) + " --out " + q(out) + kQuick).exitCode, 0);
  const fs::path other = m_dir / "other.dmsite";
  ASSERT_EQ(cli("site create " + q(other) + " --name other").exitCode, 0);
  ASSERT_EQ(cli("site add-blows " + q(other) + " --pile P1 --event eod --date 2026-05-02 " +
                q(dm::test::sourcePath("data/hpile30_friction.csv")))
                .exitCode,
            0);
  const CliResult r = cli("merge " + q(out) + " --site " + q(other));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("pile P1, eod blow 1 has another record in"), std::string::npos) << r.err;
  const dm::SiteDatabase db = dm::SiteDatabase::openReadOnly(other.string());
  EXPECT_TRUE(db.blowResults(db.findEvent("P1", dm::SiteEventKind::EndOfDrive)).empty());
}

// On the demonstration site (core/site/DemoSite, `site demo`, matched there by `site match` with its defaults),
// site: rows of every blow of a pile, both events, with the batch's defaults give the very R_o stored.
TEST_F(CliBatchSite, DemoSiteRowsGiveTheCapacitiesSiteMatchStored) {
  const CliResult demo = cli("site demo " + q(m_dir / "demo") + " --piles 1");
  ASSERT_EQ(demo.exitCode, 0) << demo.err;
  const fs::path site = m_dir / "demo" / "demo.dmsite";
  std::vector<std::string> rows;
  std::vector<double> stored;
  {
    const dm::SiteDatabase db = dm::SiteDatabase::openReadOnly(site.string());
    for (const dm::SiteEvent& e : db.events(*db.findPile("P1")))
      for (const dm::SiteBlowResult& b : db.blowResults(e.id)) {
        rows.push_back("site:demo/demo.dmsite#P1/" + dm::toString(e.kind) + "@" + e.dateTime + "/" +
                       std::to_string(b.number));
        stored.push_back(b.result.capacity_N);
      }
  }
  ASSERT_EQ(rows.size(), 6u);  // 4 end-of-drive blows and 2 restrike blows
  const fs::path manifest = m_dir / "demo.csv";
  {
    std::ofstream out(manifest);
    out << "record\n";
    for (const std::string& r : rows) out << r << "\n";
  }
  const fs::path out = m_dir / "out";
  const CliResult r = cli("batch --manifest " + q(manifest) + " --out " + q(out) + " --jobs 2");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double capacity = rowFile(out, static_cast<int>(i)).at("result").at("capacity_N").get<double>();
    EXPECT_NEAR(capacity, stored[i], 1e-9 * stored[i]) << rows[i];
  }
}

}  // namespace
