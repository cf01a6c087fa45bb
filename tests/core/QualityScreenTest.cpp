// Data-quality screening (issue #15): every generated fault is flagged by the check its truth names,
// sound records raise nothing, and the bundled fault-free records give no fails and at most 5 % warns.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "quality/QualityCheckText.h"
#include "quality/QualityLimits.h"
#include "quality/QualityScreen.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kChecks{"proportionality", "force_agreement", "motion_agreement", "velocity_drift",
                                       "clipping",        "loose_gauge",     "pretrigger",       "sampling",
                                       "wave_speed",      "calibration"};

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

//! The records of a folder that have a truth file beside them, sorted.
std::vector<fs::path> recordsIn(const std::string& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dm::test::sourcePath(folder))) {
    const fs::path p = e.path();
    if (p.extension() != ".csv") continue;
    if (!fs::exists(fs::path(p).replace_extension(".truth.json"))) continue;
    out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

dm::QualityReport screenFile(const fs::path& p) {
  const dm::Record rec = dm::RecordReader().readFile(p.string());
  const dm::BlowSignals blow = dm::condition(rec);
  return dm::QualityScreen().screen(rec, blow);
}

char letter(dm::QualityStatus s) {
  return s == dm::QualityStatus::Pass ? '.' : (s == dm::QualityStatus::Warn ? 'W' : 'F');
}

//! Value and limit are the same kind of number (issue #15, C: not a ratio of 1.51 beside a deviation of 0.2):
//! the status follows from holding the value against the limit by the check's own rule, the limit of a band
//! is the band's end on the value's side, and the limit's text names the same number as the limit.
void expectValueAndLimitComparable(const dm::QualityCheck& q, const std::string& where,
                                   std::set<std::string>* seen = nullptr) {
  const std::string what = where + ": " + q.name + " " + dm::toString(q.status) + " value " + std::to_string(q.value) +
                           " limit " + std::to_string(q.limit) + " (" + dm::toString(q.rule) + "): " + q.message;
  if (!std::isfinite(q.value)) {
    EXPECT_EQ(q.status, dm::QualityStatus::Pass) << what;  // not judged
    EXPECT_EQ(dm::checkValueText(q), "\u2014") << what;
    return;
  }
  ASSERT_TRUE(std::isfinite(q.limit)) << what;
  bool beyond = false;
  switch (q.rule) {
    case dm::LimitRule::AtMost:
      beyond = q.value > q.limit;
      EXPECT_EQ(dm::checkLimitText(q), "\u2264 " + dm::qualityQuantityText(q.limit, q.unit)) << what;
      break;
    case dm::LimitRule::AtLeast:
      beyond = q.value < q.limit;
      EXPECT_EQ(dm::checkLimitText(q), "\u2265 " + dm::qualityQuantityText(q.limit, q.unit)) << what;
      break;
    case dm::LimitRule::Within: {
      ASSERT_TRUE(std::isfinite(q.bandLow) && std::isfinite(q.bandHigh)) << what;
      ASSERT_LT(q.bandLow, q.bandHigh) << what;
      EXPECT_TRUE(q.limit == q.bandLow || q.limit == q.bandHigh) << what;
      const double centre = 0.5 * (q.bandLow + q.bandHigh);
      if (std::fabs(q.value - centre) > 1e-9 * std::max(1.0, std::fabs(centre))) {
        EXPECT_EQ(q.limit, q.value < centre ? q.bandLow : q.bandHigh) << what;
      }
      beyond = q.value < q.bandLow || q.value > q.bandHigh;
      // The ratios are banded about 1, the shift about 0: value and band are the same kind of number.
      EXPECT_TRUE(q.bandLow <= 1.0 && q.bandHigh >= 1.0 ? q.unit != "s" : q.unit == "s") << what;
      break;
    }
  }
  EXPECT_EQ(beyond, q.status != dm::QualityStatus::Pass) << what;
  if (seen) seen->insert(q.name + " " + dm::toString(q.rule) + " " + dm::toString(q.status));
}

TEST(QualityScreen, EveryFaultIsFlaggedByItsCheckAndCleanRecordsRaiseNothing) {
  const auto files = recordsIn("data/faults");
  ASSERT_GE(files.size(), 20u);
  std::printf("%-36s %-18s %-17s", "record", "fault", "expected check");
  for (const auto& c : kChecks) std::printf(" %-6.6s", c.c_str());
  std::printf("\n");
  std::map<std::string, int> faultsSeen;
  int clean = 0;
  for (const auto& f : files) {
    const nlohmann::json truth = readJson(fs::path(f).replace_extension(".truth.json"));
    const dm::QualityReport r = screenFile(f);
    const bool faulty = truth.contains("faults") && !truth["faults"].empty();
    const std::string expected = faulty ? truth["faults"][0]["check"].get<std::string>() : "-";
    const std::string fault = faulty ? truth["faults"][0]["name"].get<std::string>() : "none";
    std::printf("%-36s %-18s %-17s", f.filename().string().c_str(), fault.c_str(), expected.c_str());
    for (const auto& c : kChecks) {
      const dm::QualityCheck* q = r.find(c);
      ASSERT_NE(q, nullptr) << c;
      std::printf(" %c%-5.3g", letter(q->status), q->value);
    }
    std::printf("\n");
    if (faulty) {
      ++faultsSeen[truth["faults"][0]["name"].get<std::string>()];
      const dm::QualityCheck* q = r.find(expected);
      ASSERT_NE(q, nullptr) << expected;
      EXPECT_NE(q->status, dm::QualityStatus::Pass) << f << ": " << expected << " = " << q->value << ": " << q->message;
      EXPECT_NE(r.overall(), dm::QualityStatus::Pass) << f;
    } else {
      ++clean;
      for (const auto& q : r.checks())
        EXPECT_EQ(q.status, dm::QualityStatus::Pass) << f << ": " << q.name << " = " << q.value << ": " << q.message;
    }
  }
  EXPECT_GE(clean, 4);
  // At least two records of every fault of the catalogue.
  for (const char* name : {"accel_zero_shift", "loose_gauge", "bending", "accel_calibration", "strain_calibration",
                           "clipping", "strain_offset", "wave_speed"})
    EXPECT_GE(faultsSeen[name], 2) << name;
}

TEST(QualityScreen, NoFailsAndAtMostFivePercentWarnsOnRecordsWithoutAMeasurementFault) {
  std::vector<fs::path> files = recordsIn("data");
  for (const char* folder : {"data/twins", "data/doctor"}) {
    const auto more = recordsIn(folder);
    files.insert(files.end(), more.begin(), more.end());
  }
  ASSERT_GE(files.size(), 40u);
  int fails = 0;
  int warns = 0;
  std::map<std::string, int> firing;
  for (const auto& f : files) {
    const dm::QualityReport r = screenFile(f);
    // A signal lag (data/doctor/lag_*) is a measurement effect of its own: proportionality may show it.
    const bool lag = f.filename().string().rfind("lag_", 0) == 0;
    dm::QualityStatus worst = dm::QualityStatus::Pass;
    for (const auto& q : r.checks()) {
      if (q.status == dm::QualityStatus::Pass) continue;
      const std::string folder = f.parent_path().filename().string();
      std::printf("%-8s %-28s %-16s %s %.4g (%s)\n", folder.c_str(), f.filename().string().c_str(), q.name.c_str(),
                  dm::toString(q.status).c_str(), q.value, q.message.c_str());
      if (lag && q.name == "proportionality") continue;
      ++firing[q.name];
      worst = dm::worse(worst, q.status);
    }
    if (worst == dm::QualityStatus::Fail) ++fails;
    if (worst == dm::QualityStatus::Warn) ++warns;
  }
  std::printf("fault-free records: %zu, fails %d, warns %d (%.1f %%)\n", files.size(), fails, warns,
              100.0 * warns / static_cast<double>(files.size()));
  for (const auto& [name, count] : firing) std::printf("  %s fired on %d\n", name.c_str(), count);
  EXPECT_EQ(fails, 0);
  EXPECT_LE(warns, static_cast<int>(0.05 * static_cast<double>(files.size())));
}

TEST(QualityScreen, LagShowsInProportionalityOnTheDoctorLagRecords) {
  for (const char* name : {"data/doctor/lag_steel18.csv", "data/doctor/lag_hp25.csv"}) {
    const dm::QualityReport r = screenFile(dm::test::sourcePath(name));
    EXPECT_NE(r.find("proportionality")->status, dm::QualityStatus::Pass) << name;
  }
}

TEST(QualityScreen, EveryContractCheckIsReportedAndTheOverallIsTheWorst) {
  const dm::QualityReport r = screenFile(dm::test::sourcePath("data/faults/clipping_steel18.csv"));
  ASSERT_EQ(r.checks().size(), kChecks.size());
  for (std::size_t i = 0; i < kChecks.size(); ++i) EXPECT_EQ(r.checks()[i].name, kChecks[i]);
  EXPECT_EQ(r.overall(), dm::QualityStatus::Fail);
  const dm::QualityCheck* clip = r.find("clipping");
  EXPECT_EQ(clip->channels, (std::vector<std::string>{"A1", "A2"}));
  ASSERT_TRUE(clip->faultStart_s && clip->faultEnd_s);
  EXPECT_LT(*clip->faultStart_s, *clip->faultEnd_s);
  EXPECT_NE(r.summary(dm::QualityStatus::Fail).find("clipping A1, A2"), std::string::npos) << r.summary();
  const nlohmann::json j = r.toJson(true);
  EXPECT_EQ(j["status"], "fail");
  for (const auto& c : j["checks"]) EXPECT_NE(c["status"], "pass");
}

TEST(QualityScreen, AnObservedSetFarFromDfnIsFlaggedAndOneThatFitsIsNot) {
  const fs::path f = dm::test::sourcePath("data/faults/clean_conc16.csv");
  const dm::Record rec = dm::RecordReader().readFile(f.string());
  const dm::BlowSignals blow = dm::condition(rec);
  const double dfn = blow.displacement(blow.size() - 1) - blow.displacement(blow.impactIndex());
  dm::ScreenOptions o;
  o.finalSet_m = dfn;
  EXPECT_EQ(dm::QualityScreen().screen(rec, blow, o).find("velocity_drift")->status, dm::QualityStatus::Pass);
  o.finalSet_m = 0.25 * dfn;  // the set the crew measured is a quarter of what the record integrates to
  const dm::QualityReport report = dm::QualityScreen().screen(rec, blow, o);  // q points into it
  const dm::QualityCheck* q = report.find("velocity_drift");
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->status, dm::QualityStatus::Fail) << q->message;
  EXPECT_NE(q->message.find("observed set"), std::string::npos);
}

TEST(QualityScreen, ARecordShorterThanFourLOverCFailsSampling) {
  dm::Record rec = dm::RecordReader().readFile(dm::test::sourcePath("data/faults/clean_conc16.csv"));
  const dm::BlowSignals full = dm::condition(rec);
  // Keep 3 L/c after impact.
  const int keep = full.impactIndex() + static_cast<int>(3.0 * full.travelTime_s / full.sampleInterval());
  rec.time_s.conservativeResize(keep);
  for (auto& c : rec.force_N) c.conservativeResize(keep);
  for (auto& c : rec.motion) c.conservativeResize(keep);
  const dm::BlowSignals blow = dm::condition(rec);
  const dm::QualityReport report = dm::QualityScreen().screen(rec, blow);  // q points into it
  const dm::QualityCheck* q = report.find("sampling");
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->status, dm::QualityStatus::Fail) << q->message;
  EXPECT_EQ(q->unit, "L/c");
  EXPECT_NEAR(q->value, 3.0, 0.05);
}

// Regression: the demonstration site's time columns, k * 1e-4 s with round-off, gave 9999.9999 Hz and a
// sampling warning "10 kHz (limit >= 10 kHz)" on every blow of some piles.
TEST(QualityScreen, RoundOffInTheTimeColumnDoesNotMakeTenKilohertzTooSlow) {
  dm::Record rec = dm::RecordReader().readFile(dm::test::sourcePath("data/faults/clean_conc16.csv"));
  ASSERT_NEAR(rec.samplingRate(), 20000.0, 1e-6) << "the test halves a 20 kHz record";
  const Eigen::Index half = rec.time_s.size() / 2;
  const auto everySecond = [half](Eigen::VectorXd& v) {
    for (Eigen::Index k = 0; k < half; ++k) v(k) = v(2 * k);
    v.conservativeResize(half);
  };
  everySecond(rec.time_s);
  for (auto& c : rec.force_N) everySecond(c);
  for (auto& c : rec.motion) everySecond(c);
  const double dt = 1.0e-4;
  double t = rec.time_s(0);
  for (Eigen::Index k = 0; k < rec.time_s.size(); ++k, t += dt) rec.time_s(k) = t * (1.0 + 2e-9);
  ASSERT_LT(rec.samplingRate(), 10000.0);  // what the limit used to see
  const dm::BlowSignals blow = dm::condition(rec);
  const dm::QualityReport report = dm::QualityScreen().screen(rec, blow);  // q points into it
  const dm::QualityCheck* q = report.find("sampling");
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->status, dm::QualityStatus::Pass) << q->message;
  // A real 9990 Hz logger still warns.
  for (Eigen::Index k = 0; k < rec.time_s.size(); ++k) rec.time_s(k) = static_cast<double>(k) / 9990.0;
  const dm::BlowSignals slow = dm::condition(rec);
  const dm::QualityReport slowReport = dm::QualityScreen().screen(rec, slow);
  ASSERT_NE(slowReport.find("sampling"), nullptr);
  EXPECT_EQ(slowReport.find("sampling")->status, dm::QualityStatus::Warn);
}

// Regression: the demonstration site's records ended 5.999 L/c after impact and read "ends 6.00 L/c"
// beside a warning at "limit >= 6 L/c", with "needs at least 4 L/c" in the same sentence.
TEST(QualityScreen, ARecordJustShortOfTheRecommendedLengthSaysSoWithoutRoundingUp) {
  dm::Record rec = dm::RecordReader().readFile(dm::test::sourcePath("data/faults/clean_conc16.csv"));
  const dm::BlowSignals full = dm::condition(rec);
  const int keep = full.impactIndex() + static_cast<int>(5.999 * full.travelTime_s / full.sampleInterval());
  rec.time_s.conservativeResize(keep);
  for (auto& c : rec.force_N) c.conservativeResize(keep);
  for (auto& c : rec.motion) c.conservativeResize(keep);
  const dm::BlowSignals blow = dm::condition(rec);
  const dm::QualityReport report = dm::QualityScreen().screen(rec, blow);
  const dm::QualityCheck* q = report.find("sampling");
  ASSERT_NE(q, nullptr);
  ASSERT_EQ(q->status, dm::QualityStatus::Warn) << q->message;
  ASSERT_LT(q->value, 6.0);
  EXPECT_EQ(q->message.find("6.00 L/c after"), std::string::npos) << q->message;
  EXPECT_NE(q->message.find("6 L/c are recommended"), std::string::npos) << q->message;
  EXPECT_NE(q->message.find("at least 4 L/c"), std::string::npos) << q->message;
}

TEST(QualityScreen, PostMatchChecksFollowTheVendorRatiosAndTheToeQuake) {
  const dm::QualityScreen screen;
  const auto status = [&](double ru, double fmx, double toe, double quake, const char* which) {
    dm::QualityReport r;
    screen.addMatchChecks(r, {ru, fmx, toe, quake});
    return r.find(which)->status;
  };
  EXPECT_EQ(status(1.2e6, 1.0e6, 0.01, 0.0025, "ru_over_fmx"), dm::QualityStatus::Pass);
  EXPECT_EQ(status(1.4e6, 1.0e6, 0.01, 0.0025, "ru_over_fmx"), dm::QualityStatus::Warn);
  EXPECT_EQ(status(1.7e6, 1.0e6, 0.01, 0.0025, "ru_over_fmx"), dm::QualityStatus::Fail);
  EXPECT_EQ(status(1.0e6, 1.0e6, 0.0030, 0.0025, "mobilization"), dm::QualityStatus::Pass);
  EXPECT_EQ(status(1.0e6, 1.0e6, 0.0020, 0.0025, "mobilization"), dm::QualityStatus::Warn);
  dm::QualityReport r;
  screen.addMatchChecks(r, {1.0e6, 1.0e6, 0.0020, 0.0025});
  EXPECT_NE(r.find("mobilization")->message.find("lower bound"), std::string::npos);
}

TEST(QualityScreen, ValueAndLimitAreTheSameKindOfNumberAndTheStatusFollowsFromThem) {
  std::vector<fs::path> files = recordsIn("data/faults");
  for (const char* folder : {"data", "data/doctor"}) {
    const auto more = recordsIn(folder);
    files.insert(files.end(), more.begin(), more.end());
  }
  std::set<std::string> seen;
  const dm::QualityScreen screen;
  for (const auto& f : files) {
    const dm::Record rec = dm::RecordReader().readFile(f.string());
    const dm::BlowSignals blow = dm::condition(rec);
    const dm::QualityReport r = screen.screen(rec, blow);
    for (const auto& q : r.checks()) expectValueAndLimitComparable(q, f.filename().string(), &seen);
  }
  // Replay factors (banded about 1 on both sides), an observed set, a short record, the post-match checks.
  const fs::path clean = dm::test::sourcePath("data/faults/clean_conc16.csv");
  const dm::Record rec = dm::RecordReader().readFile(clean.string());
  for (const std::vector<double>& factors :
       {std::vector<double>{1.0, 0.9}, std::vector<double>{1.02, 1.0}, std::vector<double>{1.5, 1.0}}) {
    dm::ScreenOptions o;
    o.conditioning.forceCalibration = factors;
    o.finalSet_m = 0.1e-3;
    const dm::BlowSignals blow = dm::condition(rec, o.conditioning);
    const dm::QualityReport r = screen.screen(rec, blow, o);
    for (const auto& q : r.checks()) expectValueAndLimitComparable(q, "factors", &seen);
  }
  // A force late against Z v by a few samples: the time shift (banded about 0 s) is the value shown.
  for (const int lag : {2, 3, 4, 6}) {
    dm::Record late = rec;
    for (auto& f : late.force_N) {
      const Eigen::VectorXd head = f.head(f.size() - lag);
      f.tail(f.size() - lag) = head;
    }
    const dm::BlowSignals blow = dm::condition(late);
    const dm::QualityReport r = screen.screen(late, blow);
    const dm::QualityCheck* p = r.find("proportionality");
    std::printf("  lag %d samples: %s %s %s limit %s\n", lag, dm::toString(p->status).c_str(), p->unit.c_str(),
                dm::checkValueText(*p).c_str(), dm::checkLimitText(*p).c_str());
    expectValueAndLimitComparable(*p, "lag " + std::to_string(lag), &seen);
    EXPECT_EQ(p->unit, "s");
    EXPECT_EQ(p->status, lag == 6 ? dm::QualityStatus::Fail : dm::QualityStatus::Warn);
  }
  for (const auto& in :
       {dm::MatchScreenInput{1.2e6, 1.0e6, 0.01, 0.0025}, dm::MatchScreenInput{1.4e6, 1.0e6, 0.002, 0.0025},
        dm::MatchScreenInput{1.7e6, 1.0e6, 0.0, 0.0025}}) {
    dm::QualityReport r;
    screen.addMatchChecks(r, in);
    for (const auto& q : r.checks()) expectValueAndLimitComparable(q, "match", &seen);
  }
  for (const auto& k : seen) std::printf("  seen %s\n", k.c_str());
  // The checks whose value is a ratio about 1 are held against a band about 1, warned and failed.
  for (const char* k :
       {"proportionality within fail", "proportionality within warn", "motion_agreement within fail",
        "wave_speed within fail", "calibration within warn", "calibration within fail", "clipping at_most fail",
        "sampling at_least pass", "mobilization at_least warn", "ru_over_fmx at_most fail"})
    EXPECT_EQ(seen.count(k), 1U) << k;

  // The case of the issue: F/Zv = 1.23 (both strain gauges 18 % high) beside its band, not beside 0.2.
  const dm::QualityReport r = screenFile(dm::test::sourcePath("data/faults/strain_calibration_both_conc16.csv"));
  const dm::QualityCheck* p = r.find("proportionality");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->status, dm::QualityStatus::Fail);
  EXPECT_EQ(p->rule, dm::LimitRule::Within);
  EXPECT_NEAR(p->value, 1.23, 0.01);
  EXPECT_DOUBLE_EQ(p->limit, 1.2);
  EXPECT_DOUBLE_EQ(p->bandLow, 0.8);
  EXPECT_EQ(dm::checkValueText(*p), "1.232");
  EXPECT_EQ(dm::checkLimitText(*p), "0.80 \u2013 1.20");
  const nlohmann::json j = dm::toJson(*p);
  EXPECT_EQ(j["rule"], "within");
  EXPECT_EQ(j["band"], nlohmann::json::array({0.8, 1.2}));
  EXPECT_DOUBLE_EQ(j["limit"].get<double>(), 1.2);
}

TEST(QualityCheckText, TimesInMsRatesInKhzBandsAboutZeroAsPlusMinus) {
  dm::QualityCheck q;
  q.unit = "s";
  q.value = -0.3e-3;
  q.rule = dm::LimitRule::Within;
  q.bandLow = -0.25e-3;
  q.bandHigh = 0.25e-3;
  q.limit = q.bandLow;
  EXPECT_EQ(dm::checkValueText(q), "-0.3 ms");
  EXPECT_EQ(dm::checkLimitText(q), "\u00b10.25 ms");
  EXPECT_EQ(dm::qualityQuantityText(12000.0, "Hz"), "12 kHz");
  EXPECT_EQ(dm::qualityQuantityText(18.0, "samples"), "18 samples");
  EXPECT_EQ(dm::qualityQuantityText(std::nan(""), "ratio"), "\u2014");
  q.rule = dm::LimitRule::AtLeast;
  q.unit = "Hz";
  q.limit = 10000.0;
  EXPECT_EQ(dm::checkLimitText(q), "\u2265 10 kHz");
  // A ratio banded about 1: three decimals for the value, the band's ends as exact as they are.
  q.rule = dm::LimitRule::Within;
  q.unit = "factor";
  q.value = 1.0;
  q.bandLow = 1.0 - 0.025;
  q.bandHigh = 1.0 + 0.025;
  q.limit = q.bandHigh;
  EXPECT_EQ(dm::checkValueText(q), "1.000");
  EXPECT_EQ(dm::checkLimitText(q), "0.975 \u2013 1.025");
}

TEST(QualityLimits, RoundTripsThroughJsonAndRejectsBadLimits) {
  dm::QualityLimits l;
  l.ruOverFmx = {1.25, 1.5};
  l.samplingRate_Hz = {12000.0, 6000.0};
  const dm::QualityLimits back = dm::QualityLimits::fromJson(l.toJson());
  EXPECT_EQ(back.toJson(), l.toJson());
  EXPECT_DOUBLE_EQ(back.ruOverFmx.fail, 1.5);
  EXPECT_THROW(dm::QualityLimits::fromJson({{"ru_over_fmx", {{"warn", 2.0}, {"fail", 1.5}}}}), std::invalid_argument);
  EXPECT_THROW(dm::QualityLimits::fromJson({{"sampling_rate_Hz", {{"warn", 4000.0}}}}), std::invalid_argument);
  EXPECT_THROW(dm::QualityLimits::fromJson({{"no_such_limit", {{"warn", 1.0}}}}), std::invalid_argument);
  EXPECT_THROW(dm::QualityLimits::fromJson({{"clipping_run_samples", {{"warn", -1.0}}}}), std::invalid_argument);
  const fs::path p = dm::test::tempRoot() / "limits.json";
  l.saveFile(p.string());
  EXPECT_EQ(dm::QualityLimits::fromFile(p.string()).toJson(), l.toJson());
  try {
    (void)dm::QualityLimits::fromFile((dm::test::tempRoot() / "missing.json").string());
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos);
  }
}

// A fault acts after the noise: the channels it does not touch are those of the sound record.
TEST(SynthFaults, LeaveTheOtherChannelsAndTheTruthAloneAndDrawTheirMagnitudeFromTheSeed) {
  nlohmann::json model = readJson(dm::test::sourcePath("data/faults/models/clean_conc16.json"));
  const dm::SynthResult sound = dm::RecordGenerator(dm::SynthModel::fromJson(model)).generate();
  model["faults"] = {{{"name", "clipping"}, {"fraction", nlohmann::json::array({0.5, 0.6})}}};
  const dm::SynthResult clipped = dm::RecordGenerator(dm::SynthModel::fromJson(model)).generate();
  EXPECT_EQ(clipped.record.force_N[0], sound.record.force_N[0]);
  EXPECT_EQ(clipped.record.force_N[1], sound.record.force_N[1]);
  EXPECT_NE(clipped.record.motion[0], sound.record.motion[0]);
  EXPECT_DOUBLE_EQ(clipped.truth.totalUltimate_N, sound.truth.totalUltimate_N);
  ASSERT_EQ(clipped.truth.faults.size(), 1u);
  const double fraction = clipped.truth.faults[0]["fraction"].get<double>();
  EXPECT_GE(fraction, 0.5);
  EXPECT_LE(fraction, 0.6);
  EXPECT_EQ(clipped.truth.faults[0]["check"], "clipping");
  const double peak = sound.record.motion[0].cwiseAbs().maxCoeff();
  EXPECT_NEAR(clipped.record.motion[0].maxCoeff(), fraction * peak, 1e-9 * peak);
  // Same seed, same draw.
  const dm::SynthResult again = dm::RecordGenerator(dm::SynthModel::fromJson(model)).generate();
  EXPECT_EQ(again.truth.faults[0]["fraction"], clipped.truth.faults[0]["fraction"]);
  // A sound model's truth carries no "faults" key (bundled truths stay as they are).
  EXPECT_FALSE(sound.truth.toJson().contains("faults"));
}

TEST(SynthFaults, BadSpecificationsNameTheProblem) {
  nlohmann::json model = readJson(dm::test::sourcePath("data/faults/models/clean_conc16.json"));
  const auto message = [&](const nlohmann::json& faults) {
    model["faults"] = faults;
    try {
      (void)dm::SynthModel::fromJson(model);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{{"name", "nosuch"}}}).find("unknown fault 'nosuch'"), std::string::npos);
  EXPECT_NE(message({{{"name", "clipping"}}}).find("\"fraction\" is missing"), std::string::npos);
  EXPECT_NE(message({{{"name", "clipping"}, {"fraction", 3.0}}}).find("outside"), std::string::npos);
  EXPECT_NE(message({{{"name", "bending"}, {"amplitude", 0.1}, {"typo", 1}}}).find("unknown key \"typo\""),
            std::string::npos);
  EXPECT_NE(message({{{"name", "strain_offset"}, {"channel", 1.5}, {"offset", 0.1}}}).find("faults[0]"),
            std::string::npos);
}

}  // namespace
