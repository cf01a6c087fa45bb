// The driving log (core/drive): the CSV in SI and US columns, the blow-depth rule against hand numbers, and
// bad files reported with their name and line.

#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "drive/DrivingLog.h"
#include "drive/DrivingLogReader.h"
#include "record/RecordError.h"
#include "units/Units.h"

namespace {

dm::DrivingLog readLog(const std::string& text) {
  std::istringstream in(text);
  return dm::DrivingLogReader::read(in, "log.csv");
}

// Read error: the message, or "" when the text reads.
std::string readError(const std::string& text) {
  try {
    (void)readLog(text);
  } catch (const dm::RecordError& e) {
    return e.what();
  }
  return "";
}

TEST(DrivingLog, BlowDepthsFollowTheCumulativeCount) {
  // Increments (by hand): [4.75, 5.00] 4 blows, [5.00, 5.25] 8 blows, [5.25, 5.50] 0 blows (the pile ran),
  // [5.50, 6.00] at 10 per 0.25 m = 20 blows. Cumulative: 4, 12, 12, 32.
  const dm::DrivingLog log = readLog(
      "# toe depth below grade\ndepth_m,blows_per_0.25m,stroke_m\n5.00,4,1.2\n5.25,8,1.3\n5.50,0,1.3\n6.00,10,1.4\n");
  ASSERT_EQ(log.rows().size(), 4U);
  EXPECT_DOUBLE_EQ(log.rows()[0].fromDepth_m, 4.75);  // the first increment is one counting unit long
  EXPECT_DOUBLE_EQ(log.totalBlows(), 32.0);
  EXPECT_DOUBLE_EQ(log.finalDepth_m(), 6.0);
  EXPECT_DOUBLE_EQ(*log.depthOfBlow_m(1), 4.75 + 0.25 / 4);    // first of the 4 blows of [4.75, 5.00]
  EXPECT_DOUBLE_EQ(*log.depthOfBlow_m(4), 5.00);               // the last blow ends its increment
  EXPECT_DOUBLE_EQ(*log.depthOfBlow_m(5), 5.00 + 0.25 / 8);    // into the second increment
  EXPECT_DOUBLE_EQ(*log.depthOfBlow_m(12), 5.25);              // not in the blowless increment
  EXPECT_DOUBLE_EQ(*log.depthOfBlow_m(13), 5.50 + 0.50 / 20);  // the run is skipped
  EXPECT_DOUBLE_EQ(*log.depthOfBlow_m(32), 6.00);
  EXPECT_FALSE(log.depthOfBlow_m(33));  // beyond the log
  EXPECT_FALSE(log.depthOfBlow_m(0));
  EXPECT_EQ(*log.incrementOfBlow(13), 3U);
  EXPECT_DOUBLE_EQ(*log.rows()[1].stroke_m, 1.3);
}

TEST(DrivingLog, UsColumnsAreConvertedToSi) {
  // 12 blows per ft over [19 ft, 20 ft] and 24 per ft over [20, 21] ft: 12 and 24 blows.
  const dm::DrivingLog log = readLog("stroke_ft,depth_ft,blows_per_ft,remark\n5,20,12,x\n6,21,24,\"a, b\"\n");
  ASSERT_EQ(log.rows().size(), 2U);
  EXPECT_DOUBLE_EQ(log.rows()[0].fromDepth_m, 19.0 * dm::units::ft);
  EXPECT_DOUBLE_EQ(log.rows()[1].depth_m, 21.0 * dm::units::ft);
  EXPECT_DOUBLE_EQ(log.rows()[0].blowsPer025m, 12.0 * 0.25 / dm::units::ft);
  EXPECT_NEAR(log.totalBlows(), 36.0, 1e-9);
  EXPECT_DOUBLE_EQ(*log.rows()[1].stroke_m, 6.0 * dm::units::ft);
  // Blow 18 is the 6th of the 24 in [20, 21] ft: 20.25 ft.
  EXPECT_NEAR(*log.depthOfBlow_m(18), 20.25 * dm::units::ft, 1e-12);
  EXPECT_NEAR(*log.depthOfBlow_m(12), 20.0 * dm::units::ft, 1e-12);
}

TEST(DrivingLog, BadFilesNameTheLineAndTheProblem) {
  EXPECT_NE(readError("").find("log.csv: empty driving log"), std::string::npos) << readError("");
  const std::string noBlows = readError("depth_m,stroke_m\n1,2\n");
  EXPECT_NE(noBlows.find("log.csv:1: missing blow count column"), std::string::npos) << noBlows;
  const std::string noDepth = readError("# c\nblows_per_ft\n1\n");
  EXPECT_NE(noDepth.find("log.csv:2: missing depth column"), std::string::npos) << noDepth;
  const std::string both = readError("depth_m,depth_ft,blows_per_ft\n1,2,3\n");
  EXPECT_NE(both.find("two columns for the same quantity"), std::string::npos) << both;
  const std::string text = readError("depth_m,blows_per_0.25m\n1,4\n1.25,many\n");
  EXPECT_NE(text.find("log.csv:3: 'many' in column 'blows_per_0.25m' is not a number"), std::string::npos) << text;
  const std::string down = readError("depth_m,blows_per_0.25m\n1,4\n\n0.75,4\n");
  EXPECT_NE(down.find("log.csv:4: the depth does not increase"), std::string::npos) << down;
  const std::string negative = readError("depth_m,blows_per_0.25m\n1,-4\n");
  EXPECT_NE(negative.find("log.csv:2: the blow count is negative"), std::string::npos) << negative;
  const std::string cells = readError("depth_m,blows_per_0.25m\n1,4,5\n");
  EXPECT_NE(cells.find("log.csv:2: row has 3 cells"), std::string::npos) << cells;
  const std::string semicolons = readError("depth_m;blows_per_0.25m\n1;4\n");
  EXPECT_NE(semicolons.find("uses ';'"), std::string::npos) << semicolons;
  const std::string empty = readError("depth_m,blows_per_0.25m\n# nothing\n");
  EXPECT_NE(empty.find("no rows"), std::string::npos) << empty;
  EXPECT_THROW((void)dm::DrivingLogReader::readFile("/nonexistent/log.csv"), dm::RecordError);
}

TEST(DrivingLog, TheConstructorRefusesGapsAndBadValues) {
  EXPECT_THROW(dm::DrivingLog({{0.0, 0.25, 4, {}}, {0.30, 0.5, 4, {}}}), std::invalid_argument);  // a gap
  EXPECT_THROW(dm::DrivingLog({{0.25, 0.25, 4, {}}}), std::invalid_argument);
  EXPECT_THROW(dm::DrivingLog({{0.0, 0.25, -1, {}}}), std::invalid_argument);
  EXPECT_THROW(dm::DrivingLog({{0.0, 0.25, 1, 0.0}}), std::invalid_argument);
  EXPECT_NO_THROW(dm::DrivingLog({{0.0, 0.25, 1, 1.0}, {0.25, 0.5, 0, {}}}));
}

}  // namespace
