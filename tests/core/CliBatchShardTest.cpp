// deltamatch-cli batch --manifest / --shard / --resume and merge (issue #19, cluster-ready batch): the shards
// partition the manifest, --resume skips finished rows, bad manifests and shards exit 2 naming the problem,
// merge reports missing rows, and four shards run by GNU parallel merge to the single-process result byte for
// byte.

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "batch/ShardSpec.h"

namespace {

namespace fs = std::filesystem;
using dm::test::CliResult;
using dm::test::slurp;

class CliBatchShard : public dm::test::CliTestFixture {
 protected:
  // A manifest in m_dir; record paths are written relative to it, as a manifest moved with its data would be.
  fs::path writeManifest(const std::string& name, const std::string& header, const std::vector<std::string>& rows) {
    const fs::path p = m_dir / name;
    std::ofstream out(p);
    out << header << "\n";
    for (const std::string& r : rows) out << r << "\n";
    return p;
  }
  [[nodiscard]] std::string rel(const std::string& bundled) const {
    return fs::relative(dm::test::sourcePath(bundled), m_dir).string();
  }
  static std::string q(const fs::path& p) { return "\"" + p.string() + "\""; }
  // The row files of a result folder (row-NNNNNN.json), by name.
  static std::set<std::string> rowFiles(const fs::path& dir) {
    std::set<std::string> names;
    if (!fs::exists(dir)) return names;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") names.insert(e.path().filename().string());
    return names;
  }
  // Eight bundled records, small and quick: the thesis routine with 3 or 4 elements, one row with auto.
  fs::path quickManifest() {
    return writeManifest("blows.csv", "record,method,elements",
                         {rel("data/steel10_toe.csv") + ",thesis,3", rel("data/toledo_slow_rise.csv") + ",,",
                          rel("data/hpile30_friction.csv") + ",thesis,4", rel("data/concrete20_cohesive.csv") + ",,3",
                          rel("data/f60_mixed.csv") + ",thesis,", rel("data/doctor/none_conc16.csv") + ",thesis,3",
                          rel("data/doctor/none_steel18.csv") + ",auto,3", rel("data/doctor/drop_conc16.csv") + ",,"});
  }
  static constexpr const char* kQuickDefaults = " --method thesis --elements 3";
};

// Every row lands in exactly one shard, for N = 1..5: first the rule itself, then the CLI's files. The CLI part
// uses rows whose records do not exist: each such row gets a file recording its error at once (and the shard
// exits 2), which is all the partition needs.
TEST_F(CliBatchShard, ShardsPartitionTheManifest) {
  constexpr int kRows = 11;
  for (int n = 1; n <= 5; ++n)
    for (int row = 0; row < kRows; ++row) {
      int owners = 0;
      for (int i = 0; i < n; ++i) owners += dm::ShardSpec{i, n}.contains(row) ? 1 : 0;
      EXPECT_EQ(owners, 1) << "row " << row << " of N = " << n;
    }
  std::vector<std::string> rows;
  for (int r = 0; r < kRows; ++r) rows.push_back("missing/blow" + std::to_string(r) + ".csv");
  const fs::path manifest = writeManifest("missing.csv", "record", rows);
  for (int n = 1; n <= 5; ++n) {
    std::multiset<std::string> seen;
    for (int i = 0; i < n; ++i) {
      const fs::path out = m_dir / ("n" + std::to_string(n) + "_" + std::to_string(i));
      const CliResult r = cli("batch --manifest " + q(manifest) + " --shard " + std::to_string(i) + "/" +
                              std::to_string(n) + " --out " + q(out));
      EXPECT_EQ(r.exitCode, 2) << r.err;  // every row failed: its record is missing
      const std::set<std::string> files = rowFiles(out);
      EXPECT_EQ(files.size(), static_cast<std::size_t>((kRows - i + n - 1) / n)) << i << "/" << n;
      seen.insert(files.begin(), files.end());
      for (const std::string& f : files) {
        const nlohmann::json j = nlohmann::json::parse(slurp(out / f));
        EXPECT_EQ(j["row"].get<int>() % n, i) << f;
        EXPECT_NE(j["error"].get<std::string>().find("blow" + std::to_string(j["row"].get<int>()) + ".csv"),
                  std::string::npos)
            << j.dump();
      }
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(kRows)) << "N = " << n;
    for (int r = 0; r < kRows; ++r) {
      const std::string digits = std::to_string(r);
      const std::string name = "row-" + std::string(6 - digits.size(), '0') + digits + ".json";
      EXPECT_EQ(seen.count(name), 1u) << name << " for N = " << n;
    }
  }
}

// --resume leaves finished rows alone (their files keep their time stamps) and matches the rest: a deleted
// file and a row that failed before.
TEST_F(CliBatchShard, ResumeSkipsFinishedRows) {
  const fs::path manifest =
      writeManifest("three.csv", "record",
                    {rel("data/steel10_toe.csv"), rel("data/hpile30_friction.csv"), rel("data/toledo_slow_rise.csv")});
  const fs::path out = m_dir / "out";
  const std::string run = "batch --manifest " + q(manifest) + " --out " + q(out) + kQuickDefaults;
  const CliResult first = cli(run);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_NE(first.out.find("matched 3, skipped 0"), std::string::npos) << first.out;
  ASSERT_EQ(rowFiles(out).size(), 3u);
  const fs::file_time_type t0 = fs::last_write_time(out / "row-000000.json");
  const std::string content2 = slurp(out / "row-000002.json");
  // Old enough that a rewrite would show in the time stamp on any file system.
  const fs::file_time_type old = t0 - std::chrono::hours(1);
  fs::last_write_time(out / "row-000000.json", old);
  fs::remove(out / "row-000001.json");
  const CliResult second = cli(run + " --resume");
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_NE(second.out.find("matched 1, skipped 2"), std::string::npos) << second.out;
  EXPECT_EQ(fs::last_write_time(out / "row-000000.json"), old);
  EXPECT_TRUE(fs::exists(out / "row-000001.json"));
  EXPECT_EQ(slurp(out / "row-000002.json"), content2);
  // A result file that does not parse is not finished: --resume matches its row again.
  std::ofstream(out / "row-000002.json") << "{ truncated";
  const CliResult third = cli(run + " --resume");
  ASSERT_EQ(third.exitCode, 0) << third.err;
  EXPECT_NE(third.out.find("matched 1, skipped 2"), std::string::npos) << third.out;
  EXPECT_EQ(slurp(out / "row-000002.json"), content2);
  // Other options are another result: --resume with --elements 4 matches every row again.
  const CliResult other =
      cli("batch --manifest " + q(manifest) + " --out " + q(out) + " --method thesis --elements 4 --resume");
  ASSERT_EQ(other.exitCode, 0) << other.err;
  EXPECT_NE(other.out.find("matched 3, skipped 0"), std::string::npos) << other.out;
  // Without --resume every row is matched again.
  const CliResult again = cli(run);
  EXPECT_NE(again.out.find("matched 3, skipped 0"), std::string::npos) << again.out;
}

// Bad manifests and shards: exit 2 before any work, the message naming the manifest (and its line) and the
// problem; no result folder is made.
TEST_F(CliBatchShard, BadManifestsAndShardsExitTwoNamingTheProblem) {
  const std::string good = rel("data/steel10_toe.csv");
  struct Case {
    std::string name, header;
    std::vector<std::string> rows;
    std::string shard, expected;
  };
  const std::vector<Case> cases = {
      {"norecord.csv", "method,elements", {"thesis,3"}, "0/1", "norecord.csv:1: no 'record' column"},
      {"unknown.csv", "record,elements,seed,hammer", {good + ",3,1,x"}, "0/1", "unknown column(s) 'seed', 'hammer'"},
      {"site.csv",
       "record",
       {good, "site:piles.dmsite#P1/E1/3"},
       "0/1",
       "site.csv:3: row 1: 'site:piles.dmsite#P1/E1/3': event: unknown event kind \"E1\" (expected eod, restrike or "
       "bor)"},
      {"method.csv",
       "record,method",
       {good + ",fast"},
       "0/1",
       "method.csv:2: row 0: method 'fast' is not auto or thesis"},
      {"elements.csv", "record,elements", {good + ",2"}, "0/1", "elements.csv:2: row 0: elements must be in [3, 200]"},
      {"cells.csv", "record,method", {good + ",thesis,3"}, "0/1", "cells.csv:2: row 0: 3 cells, the header has 2"},
      {"noshard.csv", "record", {good}, "4/4", "shard 4/4: the shard index must be in [0, 3]"},
      {"slash.csv", "record", {good}, "1-4", "shard '1-4' is not I/N"},
      {"zero.csv", "record", {good}, "0/0", "the shard count must be at least 1"},
  };
  for (const Case& c : cases) {
    const fs::path manifest = writeManifest(c.name, c.header, c.rows);
    const fs::path out = m_dir / ("out_" + c.name);
    const CliResult r = cli("batch --manifest " + q(manifest) + " --shard " + c.shard + " --out " + q(out));
    EXPECT_EQ(r.exitCode, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
  // Manifest mode and the positional form do not mix; manifest options need --manifest.
  const CliResult mixed = cli("batch " + q(dm::test::sourcePath("data/steel10_toe.csv")) + " --manifest x.csv");
  EXPECT_EQ(mixed.exitCode, 2) << mixed.err;
  const CliResult noManifest = cli("batch " + q(dm::test::sourcePath("data/steel10_toe.csv")) + " --shard 0/2");
  EXPECT_EQ(noManifest.exitCode, 2) << noManifest.err;
  // An output folder that cannot be made (a file is in the way): exit 2 naming it, not an internal error.
  const fs::path blocked = m_dir / "blocked";
  std::ofstream(blocked) << "a file\n";
  const CliResult unwritable =
      cli("batch --manifest " + q(writeManifest("ok.csv", "record", {good})) + " --out " + q(blocked) + kQuickDefaults);
  EXPECT_EQ(unwritable.exitCode, 2) << unwritable.err;
  EXPECT_NE(unwritable.err.find("cannot write the results in " + blocked.string()), std::string::npos)
      << unwritable.err;
  const CliResult noOut = cli("batch --manifest " + q(m_dir / "site.csv"));
  EXPECT_EQ(noOut.exitCode, 2);
  EXPECT_NE(noOut.err.find("--out"), std::string::npos) << noOut.err;
}

// merge --manifest names the rows no shard has written yet and exits 2, after writing what there is.
TEST_F(CliBatchShard, MergeWithManifestReportsMissingRows) {
  const fs::path manifest = writeManifest("four.csv", "record",
                                          {rel("data/steel10_toe.csv"), rel("data/hpile30_friction.csv"),
                                           rel("data/toledo_slow_rise.csv"), rel("data/f60_mixed.csv")});
  const fs::path out = m_dir / "out";
  const CliResult shard = cli("batch --manifest " + q(manifest) + " --shard 1/2 --out " + q(out) + kQuickDefaults);
  ASSERT_EQ(shard.exitCode, 0) << shard.err;
  const fs::path merged = m_dir / "merged.json";
  const CliResult r = cli("merge " + q(out) + " --manifest " + q(manifest) + " --json " + q(merged));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("row(s) 0, 2 missing"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(merged));
  EXPECT_EQ(j["missing_rows"], nlohmann::json({0, 2}));
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][0]["row"], 1);
  EXPECT_EQ(j["rows"][1]["row"], 3);
  // Without the manifest merge cannot know what is missing: it merges what is there and succeeds.
  const CliResult plain = cli("merge " + q(out) + " --json " + q(m_dir / "plain.json"));
  EXPECT_EQ(plain.exitCode, 0) << plain.err;
}

// The run on a cluster, here with GNU parallel: four shards at once into one folder, merged, give the very
// bytes of one process running the whole manifest (no warm start and no timing in the row files).
TEST_F(CliBatchShard, FourShardsThroughGnuParallelMergeToTheSingleProcessResult) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "GNU parallel is not on PATH (Debian: apt-get install parallel)";
  const fs::path manifest = quickManifest();
  const fs::path sharded = m_dir / "sharded", single = m_dir / "single", log = m_dir / "joblog.txt";
  const std::string cmd = "parallel --will-cite --joblog " + q(log) + " \"" + std::string(DM_CLI_PATH) +
                          "\" batch --manifest " + q(manifest) + " --shard {}/4 --out " + q(sharded) + kQuickDefaults +
                          " ::: 0 1 2 3 >" + q(m_dir / "parallel.out") + " 2>" + q(m_dir / "parallel.err");
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << slurp(m_dir / "parallel.err");
  // The job log: a header and one line per shard, each with exit value 0 (column 7).
  std::ifstream joblog(log);
  std::string line;
  std::getline(joblog, line);
  int jobs = 0;
  while (std::getline(joblog, line)) {
    ++jobs;
    std::istringstream cols(line);
    std::string seq, host, start, runtime, send, receive, exitval;
    cols >> seq >> host >> start >> runtime >> send >> receive >> exitval;
    EXPECT_EQ(exitval, "0") << line;
  }
  EXPECT_EQ(jobs, 4);
  EXPECT_EQ(rowFiles(sharded).size(), 8u);

  const CliResult one = cli("batch --manifest " + q(manifest) + " --shard 0/1 --out " + q(single) + kQuickDefaults);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const fs::path a = m_dir / "sharded.json", b = m_dir / "single.json";
  const CliResult ma = cli("merge " + q(sharded) + " --manifest " + q(manifest) + " --json " + q(a));
  ASSERT_EQ(ma.exitCode, 0) << ma.err;
  const CliResult mb = cli("merge " + q(single) + " --manifest " + q(manifest) + " --json " + q(b));
  ASSERT_EQ(mb.exitCode, 0) << mb.err;
  const std::string sa = slurp(a), sb = slurp(b);
  EXPECT_FALSE(sa.empty());
  EXPECT_TRUE(sa == sb) << "the merged shards differ from the single-process run";

  const nlohmann::json j = nlohmann::json::parse(sa);
  ASSERT_EQ(j["rows"].size(), 8u);
  EXPECT_EQ(j["capacity_by_blow"].size(), 8u);
  EXPECT_TRUE(j["missing_rows"].empty());
  EXPECT_TRUE(j["failed_rows"].empty());
  for (int r = 0; r < 8; ++r) {
    const nlohmann::json& row = j["rows"][static_cast<std::size_t>(r)];
    EXPECT_EQ(row["row"], r);
    EXPECT_FALSE(row["result"].contains("runtime_s"));
    EXPECT_GT(row["result"]["capacity_N"].get<double>(), 0.0) << r;
  }
  // The row's own cells win over the command's defaults (--method thesis --elements 3).
  EXPECT_EQ(j["rows"][2]["options"]["elements"], 4);
  EXPECT_EQ(j["rows"][2]["result"]["elements_detail"].size(), 4u);
  EXPECT_EQ(j["rows"][6]["options"]["method"], "auto");
  EXPECT_EQ(j["rows"][1]["options"]["method"], "thesis");
  EXPECT_EQ(j["rows"][1]["options"]["elements"], 3);
}

}  // namespace
