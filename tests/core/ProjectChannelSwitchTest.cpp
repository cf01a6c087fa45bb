// Per-channel averaging switches in the project file (markers.use_force_channels / use_motion_channels).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "project/ProjectFile.h"
#include "record/Conditioning.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"

namespace {

namespace fs = std::filesystem;

class ProjectChannelSwitchTest : public dm::test::CliTestFixture {
 protected:
  dm::Project mixed() const {
    dm::Project p;
    dm::ProjectBlow b;
    b.recordPath = dm::test::sourcePath("data/f60_mixed.csv");
    b.record = dm::RecordReader().readFile(b.recordPath);
    p.blows.push_back(b);
    return p;
  }
  std::string text(const fs::path& f) const {
    std::ifstream in(f, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
};

TEST_F(ProjectChannelSwitchTest, SwitchesRoundTripAndReachTheConditioning) {
  dm::Project p = mixed();
  ASSERT_EQ(p.blows[0].record.force_N.size(), 2U);
  ASSERT_EQ(p.blows[0].record.motion.size(), 2U);
  p.blows[0].useForceChannel = {true, false};
  p.blows[0].useMotionChannel = {false, true};
  const fs::path f = m_dir / "switches.dmproj";
  dm::ProjectFile::write(p, f.string());
  EXPECT_NE(text(f).find("use_force_channels"), std::string::npos);
  const dm::Project q = dm::ProjectFile::read(f.string());
  EXPECT_EQ(q.blows[0].useForceChannel, (std::vector<bool>{true, false}));
  EXPECT_EQ(q.blows[0].useMotionChannel, (std::vector<bool>{false, true}));
  const dm::ConditioningParams c = q.blows[0].conditioning();
  EXPECT_EQ(c.useForceChannel, q.blows[0].useForceChannel);
  EXPECT_EQ(c.useMotionChannel, q.blows[0].useMotionChannel);
  // The excluded channel changes the conditioned force: F is F1 alone.
  dm::ConditioningParams only1;
  only1.useForceChannel = {true, false};
  only1.useMotionChannel = {false, true};
  EXPECT_EQ(dm::condition(q.blows[0].record, c).force, dm::condition(q.blows[0].record, only1).force);
  EXPECT_NE(dm::condition(q.blows[0].record, c).force, dm::condition(q.blows[0].record).force);
}

TEST_F(ProjectChannelSwitchTest, AllOnIsNotWrittenAndReadsAsEmpty) {
  dm::Project p = mixed();
  p.blows[0].useForceChannel = {true, true};
  const fs::path f = m_dir / "allon.dmproj";
  dm::ProjectFile::write(p, f.string());
  EXPECT_EQ(text(f).find("use_force_channels"), std::string::npos);
  EXPECT_EQ(text(f).find("use_motion_channels"), std::string::npos);
  const dm::Project q = dm::ProjectFile::read(f.string());
  EXPECT_TRUE(q.blows[0].useForceChannel.empty());
  EXPECT_TRUE(q.blows[0].useMotionChannel.empty());
}

TEST_F(ProjectChannelSwitchTest, BadSwitchesAreRejected) {
  dm::Project p = mixed();
  p.blows[0].useForceChannel = {true, false};
  const fs::path f = m_dir / "bad.dmproj";
  dm::ProjectFile::write(p, f.string());
  const std::string good = text(f);
  const std::string key = "\"use_force_channels\"";
  const std::size_t at = good.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::size_t open = good.find('[', at);
  const std::size_t close = good.find(']', open);
  for (const char* bad : {"[true]", "[true, 1]", "[false, false]", "[true, false, true]"}) {
    const std::string t = good.substr(0, open) + bad + good.substr(close + 1);
    std::ofstream(f, std::ios::binary) << t;
    try {
      (void)dm::ProjectFile::read(f.string());
      ADD_FAILURE() << "no error for " << bad;
    } catch (const dm::RecordError& e) {
      EXPECT_NE(std::string(e.what()).find("use_force_channels"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
