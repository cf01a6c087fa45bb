// The code that runs on several threads (issue #17): the doctor's candidate screening (std::async workers),
// the optimizer's Jacobian columns and restarts, and batch --jobs. Each case compares the threaded run with a
// one-thread run of the same work: the work items are independent and deterministic, so any difference is a
// lost or corrupted result. The same file is the ThreadSanitizer job's test executable (dm_thread_tests,
// tests/run-sanitizers.sh), so the cases are small enough to run instrumented (about 10x slower).

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "common/ParallelFor.h"
#include "diagnose/Diagnoser.h"
#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

// The loop itself with items that share nothing but the flags: every item runs once, on the thread the
// stride gives it, and its flag is set. Under ThreadSanitizer this is the check of the flags' memory: with
// std::vector<bool> flags (shared words) it reports the data race (checked by putting them back).
TEST(Threads, ParallelForRunsEveryItemOnceAndFlagsIt) {
  for (const int threads : {1, 2, 3, 8}) {
    std::vector<int> hits(7, 0);
    const std::vector<unsigned char> done =
        dm::parallelFor(7, threads, [&](int i) { hits[static_cast<std::size_t>(i)]++; });
    ASSERT_EQ(done.size(), 7u);
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_EQ(hits[i], 1) << "threads " << threads << " item " << i;
      EXPECT_EQ(done[i], 1) << "threads " << threads << " item " << i;
    }
  }
  EXPECT_TRUE(dm::parallelFor(0, 2, [](int) {}).empty());
}

// Cancelled before the start: no item runs and no flag is set; an exception from an item reaches the caller
// after the other threads stopped.
TEST(Threads, ParallelForStopsOnCancelAndRethrows) {
  int ran = 0;
  const std::vector<unsigned char> none = dm::parallelFor(
      5, 1, [&](int) { ++ran; }, [] { return true; });
  EXPECT_EQ(ran, 0);
  for (unsigned char f : none) EXPECT_EQ(f, 0);
  EXPECT_THROW(dm::parallelFor(4, 2,
                               [](int i) {
                                 if (i == 1) throw std::runtime_error("item 1");
                               }),
               std::runtime_error);
}

dm::BlowSignals blow(const char* name) {
  return dm::condition(dm::RecordReader().readFile(dm::test::sourcePath(std::string("data/") + name + ".csv")));
}

//! A short doctor run: one round of four candidates with brief refits.
dm::DiagnoseParams briefDoctor(int threads) {
  dm::DiagnoseParams p;
  p.candidates = {dm::EffectKind::SignalLag, dm::EffectKind::ToeGap, dm::EffectKind::Hardening,
                  dm::EffectKind::DampingDrop};
  p.maxRounds = 1;
  p.scanPoints = 2;
  p.starts = 1;
  p.startIterations = 2;
  p.fitIterations = 4;
  p.finalIterations = 4;
  p.threads = threads;
  return p;
}

// Regression test of the data race in the screening (Diagnoser.cpp): the workers marked their finished
// candidates in a std::vector<bool>, whose elements share bytes, so concurrent writes were undefined and a
// finished candidate could be dropped from the round. On three threads every candidate is screened and
// scored exactly as on one.
TEST(Threads, DoctorScreeningOnThreeThreadsKeepsEveryCandidateAndScoresItAsOneThread) {
  const dm::BlowSignals b = blow("steel10_toe");
  const dm::Diagnosis serial = dm::diagnose(b, briefDoctor(1));
  const dm::Diagnosis parallel = dm::diagnose(b, briefDoctor(3));
  ASSERT_EQ(serial.rounds.size(), 1u);
  ASSERT_EQ(parallel.rounds.size(), 1u);
  const auto& s = serial.rounds[0].candidates;
  const auto& p = parallel.rounds[0].candidates;
  ASSERT_EQ(s.size(), 4u);
  ASSERT_EQ(p.size(), 4u) << "a finished candidate was lost";
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].effect.kind, p[i].effect.kind) << i;
    EXPECT_EQ(s[i].score, p[i].score) << dm::toString(s[i].effect.kind);
    EXPECT_EQ(s[i].matchQuality, p[i].matchQuality) << dm::toString(s[i].effect.kind);
  }
}

// The optimizer's forward-difference Jacobian takes its columns on several threads; each column is one forward
// run on its own copy of the model, so four threads give the one-thread solution to the last bit.
TEST(Threads, OptimizerJacobianOnFourThreadsGivesTheOneThreadSolution) {
  const dm::BlowSignals b = blow("toledo_slow_rise");
  dm::MatchRequest req;
  req.optimizer.maxIterations = 6;
  req.optimizer.restarts = 1;
  req.optimizer.computeRanges = false;
  req.optimizer.threads = 1;
  const dm::MatchReport one = dm::matchBlow(b, req);
  req.optimizer.threads = 4;
  const dm::MatchReport four = dm::matchBlow(b, req);
  ASSERT_EQ(one.solution.soil.size(), four.solution.soil.size());
  EXPECT_TRUE(one.solution.soil.ultimate_N == four.solution.soil.ultimate_N);
  EXPECT_TRUE(one.solution.soil.damping_Nspm == four.solution.soil.damping_Nspm);
  EXPECT_EQ(one.solution.quality.quality, four.solution.quality.quality);
  EXPECT_GT(one.solution.capacity(), 0.0);
}

class ThreadsCli : public dm::test::CliTestFixture {};

// batch --jobs 2 runs the blows on two threads; blows of different piles start cold, so the result per blow
// is the one of --jobs 1.
TEST_F(ThreadsCli, BatchOnTwoJobsGivesTheOneJobResult) {
  std::string args;
  for (const char* f : {"steel10_toe", "toledo_slow_rise", "hpile30_friction"})
    args += " \"" + dm::test::sourcePath(std::string("data/") + f + ".csv") + "\"";
  const std::filesystem::path a = m_dir / "one.json", b = m_dir / "two.json";
  const dm::test::CliResult r1 = cli("batch" + args + " --jobs 1 --json \"" + a.string() + "\"");
  ASSERT_EQ(r1.exitCode, 0) << r1.err;
  const dm::test::CliResult r2 = cli("batch" + args + " --jobs 2 --json \"" + b.string() + "\"");
  ASSERT_EQ(r2.exitCode, 0) << r2.err;
  const nlohmann::json j1 = nlohmann::json::parse(dm::test::slurp(a));
  const nlohmann::json j2 = nlohmann::json::parse(dm::test::slurp(b));
  ASSERT_EQ(j1["capacity_by_blow"].size(), 3u);
  ASSERT_EQ(j2["capacity_by_blow"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(j1["capacity_by_blow"][i]["record"], j2["capacity_by_blow"][i]["record"]);
    EXPECT_EQ(j1["capacity_by_blow"][i]["capacity_N"], j2["capacity_by_blow"][i]["capacity_N"]) << i;
    EXPECT_EQ(j1["capacity_by_blow"][i]["match_quality"], j2["capacity_by_blow"][i]["match_quality"]) << i;
  }
}

}  // namespace
