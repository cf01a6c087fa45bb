// A killed writer: a child process adds blows to a site, one transaction each, and reports every
// committed blow number through a pipe; the parent kills it (SIGKILL) mid-way. Afterwards the file passes
// SQLite's integrity check and every reported blow is there with its record as written.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "SiteTestData.h"
#include "TestHelpers.h"
#include "record/RecordWriter.h"
#include "site/SiteDatabase.h"

namespace {

namespace fs = std::filesystem;

std::string recordCsv(const dm::Record& r) {
  std::ostringstream out;
  dm::RecordWriter(r.sourceUnits).write(r, out);
  return out.str();
}

//! The child: adds blows from \p first on until killed, writing each committed number to \p fd.
[[noreturn]] void writeBlowsUntilKilled(const std::string& path, std::int64_t eventId, int first, int fd) {
  try {
    dm::SiteDatabase db = dm::SiteDatabase::open(path);
    for (int n = first;; ++n) {
      // 2000 samples: about 250 kB of CSV per blow, so that a kill often lands inside a transaction.
      db.addBlow(dm::test::siteBlow(eventId, n, static_cast<std::uint32_t>(n), 2000));
      const std::int32_t committed = n;
      if (write(fd, &committed, sizeof committed) != sizeof committed) _exit(3);
    }
  } catch (...) {
    _exit(2);
  }
}

TEST(SiteCrash, AKilledWriterLosesNoCommittedBlowAndLeavesTheFileIntact) {
  const fs::path dir = dm::test::tempRoot() / "site_crash";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "crash.dmsite").string();
  std::int64_t eventId = 0;
  {
    dm::SiteDatabase db = dm::SiteDatabase::create(path, {"crash", dm::units::System::SI, ""});
    dm::SitePile p;
    p.name = "P";
    const std::int64_t pileId = db.addPile(p);
    dm::SiteEvent e;
    e.pileId = pileId;
    e.dateTime = "2026-01-02";
    eventId = db.addEvent(e);
  }
  std::mt19937 rng(7);
  std::set<int> reported;
  int next = 1;  // the first blow number of the next round
  for (int round = 0; round < 5; ++round) {
    std::array<int, 2> fds{};
    ASSERT_EQ(pipe(fds.data()), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(fds[0]);
      writeBlowsUntilKilled(path, eventId, next, fds[1]);
    }
    close(fds[1]);
    // Kill after a few commits, at a random moment within the next transaction.
    const int wanted = std::uniform_int_distribution<int>(3, 12)(rng);
    int got = 0;
    std::int32_t n = 0;
    while (got < wanted && read(fds[0], &n, sizeof n) == sizeof n) {
      reported.insert(n);
      ++got;
    }
    ASSERT_EQ(got, wanted) << "round " << round << ": the child stopped early";
    std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(0, 20000)(rng)));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "round " << round;
    while (read(fds[0], &n, sizeof n) == sizeof n) reported.insert(n);  // committed before the kill
    close(fds[0]);

    dm::SiteDatabase db = dm::SiteDatabase::open(path);
    EXPECT_EQ(db.connection().queryText("PRAGMA integrity_check"), "ok") << "round " << round;
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM pragma_foreign_key_check"), 0) << "round " << round;
    const auto blows = db.blowSummaries(eventId);
    std::set<int> stored;
    for (const auto& b : blows) stored.insert(b.number);
    for (int r : reported) EXPECT_TRUE(stored.count(r)) << "round " << round << ": committed blow " << r << " lost";
    // Of this round's blows, at most the one in flight at the kill went in without being reported.
    EXPECT_LE(std::count_if(stored.begin(), stored.end(), [&](int b) { return b >= next && !reported.count(b); }), 1)
        << "round " << round;
    for (const auto& b : blows) {
      if (b.number < next) continue;  // checked in an earlier round
      const dm::Record expected = dm::test::siteRecord(static_cast<std::uint32_t>(b.number), 2000);
      ASSERT_EQ(db.recordText(b.id), recordCsv(expected)) << "blow " << b.number;
      const dm::SiteBlow loaded = db.loadBlow(b.id);
      EXPECT_EQ(recordCsv(loaded.blow.record), recordCsv(expected)) << "blow " << b.number;
      ASSERT_EQ(loaded.blow.solutions.size(), 1U);
      EXPECT_EQ(loaded.blow.solutions[0].soil.ultimate_N,
                dm::test::siteSolution(static_cast<std::uint32_t>(b.number)).soil.ultimate_N);
    }
    next = *stored.rbegin() + 1;
  }
  EXPECT_GE(reported.size(), 15U);
  fs::remove_all(dir);
}

}  // namespace
