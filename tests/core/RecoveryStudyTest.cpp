// The recovery study of the resistance distribution (data/recovery, README there): 24 seeded random blows
// generated twice, with the generator's lumped chain at 300 elements and with its characteristics pile.
// Each set is matched (method auto, N = 10) with the OTHER pile model, so the matcher's own model error is
// not hidden (no inverse crime):
// - lumped-generated records, matched with the characteristics model (the default);
// - characteristics-generated records, matched with the lumped model (App. A1) at a fine resolution, 160
//   masses (the acceptance), and at the matcher's default 40 masses (for comparison).
// Compared with the truth: the capacity R_o, the toe and the shaft (static, each with its share of S_p),
// and whether the reported toe range holds the true toe.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

struct Row {
  std::string name;
  double capacityErr = 0.0, toeErr = 0.0, shaftErr = 0.0;
  double toeLo = 0.0, toeHi = 0.0;  // the reported toe range (with the toe's S_p share), relative to the true toe
  bool toeInRange = false, capacityInRange = false;
  std::string status;
};

struct Summary {
  double medianCapacity = 0.0, medianToe = 0.0, medianShaft = 0.0, meanToe = 0.0, toeCoverage = 0.0;
  double capacityCoverage = 0.0;
  int count = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

Summary study(const std::string& folder, dm::PileModelKind matchWith, const char* label, int lumpedMasses = 0) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dm::test::sourcePath("data/recovery/" + folder)))
    if (e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Row> rows;
  for (const auto& p : files) {
    std::filesystem::path truthPath = p;
    truthPath.replace_extension(".truth.json");
    const nlohmann::json t = nlohmann::json::parse(std::ifstream(truthPath));
    const double capacity = t["capacity_N"].get<double>();
    const double toe = t["soil"]["toe_ultimate_N"].get<double>();
    const double shaft = capacity - toe;
    const dm::BlowSignals blow = dm::condition(dm::RecordReader().readFile(p.string()));
    dm::MatchRequest req;
    req.method = dm::MatchMethod::Auto;
    req.elements = 10;
    req.pileModel = matchWith;
    req.lumpedPileMasses = lumpedMasses;
    const dm::MatchReport rep = dm::matchBlow(blow, req);
    const dm::Solution& s = rep.solution;
    EXPECT_EQ(s.pileModel, matchWith);
    Row r;
    r.name = p.stem().string();
    r.capacityErr = s.capacity() / capacity - 1.0;
    r.toeErr = s.toeCapacity() / toe - 1.0;
    r.shaftErr = s.shaftCapacity() / shaft - 1.0;
    const double toeSp = s.toeCapacity() - s.toe();  // the toe's share of S_p
    r.toeInRange = s.toeRange_N[1] > 0.0 && s.toeRange_N[0] + toeSp <= toe * (1 + 1e-9) &&
                   toe <= (s.toeRange_N[1] + toeSp) * (1 + 1e-9);
    r.toeLo = (s.toeRange_N[0] + toeSp) / toe - 1.0;
    r.toeHi = (s.toeRange_N[1] + toeSp) / toe - 1.0;
    r.capacityInRange = s.capacityRange_N[0] <= capacity * (1 + 1e-9) && capacity <= s.capacityRange_N[1] * (1 + 1e-9);
    r.status = rep.statusMessage;
    rows.push_back(r);
  }
  std::printf("\n%s (%zu blows)\n%-6s %9s %9s %9s %17s %6s %6s  %s\n", label, rows.size(), "blow", "R_o err", "toe err",
              "shaft err", "toe range", "toe in", "R_o in", "status");
  Summary sum;
  std::vector<double> c, toe, shaft;
  for (const Row& r : rows) {
    std::printf("%-6s %+8.1f%% %+8.1f%% %+8.1f%% [%+6.1f, %+6.1f]%% %6s %6s  %s\n", r.name.c_str(), 100 * r.capacityErr,
                100 * r.toeErr, 100 * r.shaftErr, 100 * r.toeLo, 100 * r.toeHi, r.toeInRange ? "yes" : "no",
                r.capacityInRange ? "yes" : "no", r.status.c_str());
    c.push_back(std::fabs(r.capacityErr));
    toe.push_back(std::fabs(r.toeErr));
    shaft.push_back(std::fabs(r.shaftErr));
    sum.meanToe += r.toeErr;
    sum.toeCoverage += r.toeInRange ? 1.0 : 0.0;
    sum.capacityCoverage += r.capacityInRange ? 1.0 : 0.0;
  }
  sum.count = static_cast<int>(rows.size());
  if (sum.count > 0) {
    sum.meanToe /= sum.count;
    sum.toeCoverage /= sum.count;
    sum.capacityCoverage /= sum.count;
  }
  sum.medianCapacity = median(c);
  sum.medianToe = median(toe);
  sum.medianShaft = median(shaft);
  std::printf(
      "median |R_o err| %.1f %%, median |toe err| %.1f %%, median |shaft err| %.1f %%, mean toe err %+.1f %%, "
      "toe range holds the truth on %.0f %%, R_o range on %.0f %%\n",
      100 * sum.medianCapacity, 100 * sum.medianToe, 100 * sum.medianShaft, 100 * sum.meanToe, 100 * sum.toeCoverage,
      100 * sum.capacityCoverage);
  return sum;
}

// The issue's acceptance (#16).
void expectAcceptance(const Summary& s) {
  ASSERT_GE(s.count, 20) << "the recovery set has at least 20 blows";
  EXPECT_LE(s.medianCapacity, 0.03);
  EXPECT_LE(s.medianToe, 0.08);
  EXPECT_LE(s.medianShaft, 0.10);
  EXPECT_LE(std::fabs(s.meanToe), 0.05);
  EXPECT_GE(s.toeCoverage, 0.85);
}

// The lumped model at a fine resolution: 160 masses (16 per soil element at N = 10) instead of the matcher's
// default 40. At 40 the lumped pile's numerical dispersion moves resistance from the shaft to the toe (the
// issue's premise); the study of that default is the second test below.
constexpr int kFineLumpedMasses = 160;

const char* kLumpedLabel = "generated: lumped chain, 300 elements; matched: characteristics, N = 10";
const char* kCharacteristicsFineLabel =
    "generated: characteristics pile, 300 soil elements; matched: lumped at a fine resolution, 160 masses, N = 10";
const char* kCharacteristicsLabel =
    "generated: characteristics pile, 300 soil elements; matched: lumped, 40 masses (the default), N = 10";

// Each direction is matched once per test binary (the two tests share the characteristics direction).
const Summary& characteristicsDirection() {
  static const Summary s = study("lumped", dm::PileModelKind::Characteristics, kLumpedLabel);
  return s;
}

TEST(RecoveryStudy, BothDirectionsMeetTheIssueAcceptance) {
  expectAcceptance(characteristicsDirection());
  expectAcceptance(study("characteristics", dm::PileModelKind::Lumped, kCharacteristicsFineLabel, kFineLumpedMasses));
}

// The lumped model at the matcher's default 40 masses does not meet the acceptance (its toe is biased up by
// the dispersion); the dispersion-free model places the resistance better: on the same 24 blows, each
// matched against records from the other generator, its median toe error is the smaller one.
TEST(RecoveryStudy, CharacteristicsModelPlacesTheToeBetterThanTheDefaultLumpedModel) {
  const Summary& c = characteristicsDirection();
  const Summary l = study("characteristics", dm::PileModelKind::Lumped, kCharacteristicsLabel);
  ASSERT_GE(c.count, 20);
  ASSERT_EQ(c.count, l.count);
  EXPECT_LE(c.medianCapacity, 0.03);
  EXPECT_LE(l.medianCapacity, 0.03);
  EXPECT_LT(c.medianToe, l.medianToe) << "the characteristics model's toe should be the closer one";
}

}  // namespace
