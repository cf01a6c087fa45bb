// Issue #19 targets for the site database: opening a site of 10^5 blows and listing its piles and events
// (what `deltamatch-cli site list` does) in <= 1 s, and storing one matched blow's solution and results
// (one durable transaction) in <= 5 ms.
// The site is made once per run in a temporary file by a seeded generator: 200 piles, one end-of-drive
// event each with 500 blows, every other blow with a solution and results. The records are small synthetic
// ones (16 samples, one force and one acceleration channel, about 1.5 kB of CSV each, 10^5 different
// records, about 200 MB in all): listing must not depend on the record size, and a full-size record
// (250 kB) for each of 10^5 blows would make a 25 GB file.
// Run: dm_bench --benchmark_filter=Site

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "SiteTestData.h"
#include "site/SiteDatabase.h"

namespace {

namespace fs = std::filesystem;

constexpr int kPiles = 200;
constexpr int kBlowsPerPile = 500;

dm::Record benchRecord(std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 1.0);
  dm::Record r;
  r.name = "bench";
  r.pile = dm::PileModel::uniform(20.0, 0.0929, 3.5e10, 2450.0);
  const int n = 16;
  r.time_s = Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) * 2e-4);
  Eigen::VectorXd f(n), a(n);
  for (int i = 0; i < n; ++i) {
    f(i) = 2e6 * std::exp(-0.3 * (i - 4) * (i - 4)) + 1e3 * noise(rng);
    a(i) = 3e3 * std::exp(-0.3 * (i - 4) * (i - 4)) + 5.0 * noise(rng);
  }
  r.force_N = {f};
  r.motion = {a};
  return r;
}

// The tests' seeded solution (tests/support/SiteTestData.h), with the matcher's default N = 10.
dm::ProjectSolution benchSolution(std::mt19937& rng) {
  return dm::test::siteSolution(static_cast<std::uint32_t>(rng()), 10);
}

//! The site file, made on first use and removed at exit.
class BenchSite {
 public:
  BenchSite()
      : m_path((fs::temp_directory_path() / ("dm_bench_site_" + std::to_string(getpid()) + ".dmsite")).string()) {
    std::mt19937 rng(19);
    dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"bench", dm::units::System::SI, ""}, "bench");
    for (int p = 0; p < kPiles; ++p) {
      dm::Project project;
      for (int b = 0; b < kBlowsPerPile; ++b) {
        dm::ProjectBlow blow;
        blow.record = benchRecord(rng);
        if (b % 2 == 0) blow.solutions.push_back(benchSolution(rng));
        project.blows.push_back(std::move(blow));
      }
      dm::SiteImportOptions opt;
      opt.pileName = "P-" + std::to_string(1000 + p);
      opt.dateTime = "2026-06-01";
      opt.screenQuality = false;
      m_lastEvent = db.importProject(project, opt);  // one transaction per pile
    }
    for (const dm::SiteBlowSummary& b : db.blowSummaries(m_lastEvent)) m_blows.push_back(b.id);
  }
  ~BenchSite() { dm::test::removeSiteFiles(m_path); }
  BenchSite(const BenchSite&) = delete;
  BenchSite& operator=(const BenchSite&) = delete;
  BenchSite(BenchSite&&) = delete;
  BenchSite& operator=(BenchSite&&) = delete;

  [[nodiscard]] const std::string& path() const { return m_path; }
  //! The blows of the last pile's event.
  [[nodiscard]] const std::vector<std::int64_t>& blows() const { return m_blows; }

 private:
  std::string m_path;
  std::int64_t m_lastEvent = 0;
  std::vector<std::int64_t> m_blows;
};

const BenchSite& benchSite() {
  static const BenchSite site;
  return site;
}

void BM_SiteOpenAndListPiles(benchmark::State& state) {
  const std::string& path = benchSite().path();
  state.counters["blows"] = 0;
  for (auto _ : state) {
    const dm::SiteDatabase db = dm::SiteDatabase::open(path);
    std::int64_t blows = 0;
    for (const dm::SitePileSummary& p : db.listPiles())
      for (const dm::SiteEvent& e : db.events(p.id)) blows += e.blowCount;
    benchmark::DoNotOptimize(blows);
    state.counters["blows"] = static_cast<double>(blows);
  }
  state.counters["file_MB"] = static_cast<double>(fs::file_size(path)) / 1e6;
}

void BM_SiteAddMatchedBlowResult(benchmark::State& state) {
  const BenchSite& site = benchSite();
  dm::SiteDatabase db = dm::SiteDatabase::open(site.path(), "bench");
  std::mt19937 rng(5);
  const dm::PileModel pile = dm::PileModel::uniform(20.0, 0.0929, 3.5e10, 2450.0);
  std::size_t next = 0;
  for (auto _ : state) {  // one blow after the other, as a match of all blows of a pile stores them
    const dm::ProjectSolution s = benchSolution(rng);
    dm::SiteResult r = dm::SiteResult::of(s, pile);
    r.dataQuality = dm::QualityStatus::Pass;
    benchmark::DoNotOptimize(db.addSolution(site.blows()[next++ % site.blows().size()], s, r));
  }
}

BENCHMARK(BM_SiteOpenAndListPiles)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SiteAddMatchedBlowResult)->Unit(benchmark::kMillisecond);

}  // namespace
