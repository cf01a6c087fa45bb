// writeFileAtomically: the temporary-and-rename write must not replace what a path stands for. Found in #19
// work: `site export-csv --out /dev/stdout` (as root) replaced the /dev/stdout link with a regular file.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "common/AtomicFile.h"

namespace {

namespace fs = std::filesystem;

fs::path freshDir() {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("dm_atomic_" + std::to_string(rd()));
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AtomicFile, ReplacesAPlainFileWhole) {
  const fs::path dir = freshDir();
  const fs::path file = dir / "a.txt";
  std::ofstream(file) << "old";
  dm::writeFileAtomically(file.string(), [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(slurp(file), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a temporary file was left";
  fs::remove_all(dir);
}

TEST(AtomicFile, ALinkIsFollowedAndKept) {
  const fs::path dir = freshDir();
  const fs::path file = dir / "real.txt";
  const fs::path link = dir / "link.txt";
  std::ofstream(file) << "old";
  fs::create_symlink(file, link);
  dm::writeFileAtomically(link.string(), [](std::ostream& out) { out << "new"; });
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link))) << "the link was replaced by a file";
  EXPECT_EQ(slurp(file), "new");
  fs::remove_all(dir);
}

TEST(AtomicFile, ADeviceBehindALinkIsWrittenToNotReplaced) {
  // A link to /dev/null in a folder of our own: the old code replaced the link (never /dev/null itself).
  const fs::path dir = freshDir();
  const fs::path link = dir / "out";
  fs::create_symlink("/dev/null", link);
  EXPECT_NO_THROW(dm::writeFileAtomically(link.string(), [](std::ostream& out) { out << "discarded"; }));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_TRUE(fs::is_character_file(fs::status("/dev/null")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a temporary file was left";
  fs::remove_all(dir);
}

}  // namespace
