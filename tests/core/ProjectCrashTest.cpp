// Simulated crash during save: a child process saves the project and its autosave over and over and is
// killed (SIGKILL) at random moments; afterwards the project and the recovery file are always readable
// and hold one of the complete versions. Also: a read-only folder is reported, not silently ignored.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "TestHelpers.h"
#include "project/ProjectAutosave.h"
#include "project/ProjectFile.h"
#include "record/RecordReader.h"

namespace {

namespace fs = std::filesystem;

dm::Project project(int version) {
  dm::Project p;
  p.name = "crash test";
  p.notes = "version " + std::to_string(version);
  dm::ProjectBlow b;
  b.recordPath = dm::test::sourcePath("data/f60_mixed.csv");
  b.record = dm::RecordReader().readFile(b.recordPath);  // embedded: about 250 kB per save
  p.blows.push_back(b);
  return p;
}

TEST(ProjectCrash, KilledSavesLeaveTheProjectAndTheRecoveryFileReadable) {
  const fs::path dir = dm::test::tempRoot() / "crash";
  fs::create_directories(dir);
  const std::string path = (dir / "p.dmproj").string();
  const dm::ProjectAutosave autosave(path);
  dm::ProjectFile::write(project(0), path);
  autosave.save(project(0));
  std::mt19937 rng(42);
  const dm::Project a = project(1), b = project(2);
  for (int round = 0; round < 12; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int i = 0;; ++i) {  // until killed
        const dm::Project& p = i % 2 ? a : b;
        dm::ProjectFile::write(p, path);
        autosave.save(p);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(5, 60)(rng)));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    for (const std::string& f : {path, autosave.recoveryPath()}) {
      dm::Project q;
      ASSERT_NO_THROW(q = dm::ProjectFile::read(f)) << "round " << round << ": " << f << " unreadable";
      EXPECT_TRUE(q.notes == "version 0" || q.notes == "version 1" || q.notes == "version 2") << q.notes;
      EXPECT_EQ(q.blows.size(), 1U);
    }
  }
  ASSERT_TRUE(autosave.recover().has_value());
  autosave.discard();
  EXPECT_FALSE(autosave.recoveryAvailable());
  EXPECT_FALSE(autosave.recover().has_value());
  fs::remove_all(dir);
}

TEST(ProjectCrash, ReadOnlyLocationIsReported) {
  // /proc refuses new files for every user, root included (file permissions would not stop root).
  const std::string path = "/proc/deltamatch-readonly-test.dmproj";
  try {
    dm::ProjectFile::write(project(0), path);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("deltamatch-readonly-test"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
