// Drift and calibration options of conditioning (issue #15, 4): the acceleration zero line, the strain zero
// after the blow and the replay calibration factors. Closed forms on hand-made records, then the issue's
// acceptance on data/faults: after the zero-line correction the capacity of an accelerometer-shift record is
// within 5 % of the capacity of the same record (same model and seed) without the fault.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "project/ProjectFile.h"
#include "quality/QualityScreen.h"
#include "record/Conditioning.h"
#include "record/ConditioningJson.h"
#include "record/RecordReader.h"
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"
#include "units/Units.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

//! A 20 m steel pile record at 10 kHz: a half-sine force pulse with F = Z v (no reflection in the record,
//! the pile at rest after the pulse) and two identical channels each.
dm::Record pulseRecord() {
  dm::Record r;
  const double E = 2.07e11, rho = 7850.0, A = 0.01;
  r.pile = dm::PileModel::uniform(20.0, A, E, rho);
  const double z = r.pile.impedanceAtTop();
  const int n = 600;
  const double dt = 1e-4;
  r.time_s = Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) * dt);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n), a = f;
  const double t0 = 5e-3, tau = 2e-3, vmax = 2.0;
  for (int i = 0; i < n; ++i) {
    const double s = r.time_s(i) - t0;
    if (s > 0.0 && s < tau) {
      f(i) = z * vmax * std::sin(kPi * s / tau);
      a(i) = vmax * kPi / tau * std::cos(kPi * s / tau);
    }
  }
  r.force_N = {f, f};
  r.motion = {a, a};
  r.motionKind = dm::MotionKind::Acceleration;
  r.name = "pulse";
  return r;
}

TEST(DriftCorrection, ZeroLineRemovesAnAccelerometerStepAndMeetsItsEndCondition) {
  dm::Record r = pulseRecord();
  const dm::BlowSignals sound = dm::condition(r);
  const double ti = sound.impactTime_s;
  const double shift = 3.0;  // m/s^2 after impact, on both accelerometers
  for (Eigen::VectorXd& ch : r.motion)
    for (Eigen::Index i = 0; i < ch.size(); ++i)
      if (r.time_s(i) >= ti) ch(i) += shift;
  const dm::BlowSignals drifted = dm::condition(r);
  const int last = drifted.size() - 1;
  EXPECT_GT(drifted.velocity(last), 0.1) << "the step integrates into a drift";

  dm::ConditioningParams p;
  p.zeroLine = dm::ZeroLine::VelocityZeroAtEnd;
  const dm::BlowSignals fixed = dm::condition(r, p);
  // The pile is at rest at the end of this record, so the correction is the step itself.
  EXPECT_NEAR(fixed.zeroLineShift_mps2, shift + (sound.velocity(last) / (r.time_s(last) - ti)), 0.02 * shift);
  EXPECT_NEAR(fixed.velocity(last), 0.0, 1e-3);
  EXPECT_LT((fixed.velocity - sound.velocity).cwiseAbs().maxCoeff(), 0.01 * sound.velocity.maxCoeff());
  EXPECT_LT((fixed.acceleration - sound.acceleration).cwiseAbs().maxCoeff(), 0.02 * shift);

  // Final set: the displacement at the record end becomes the set.
  p.zeroLine = dm::ZeroLine::FinalSet;
  p.finalSet_m = sound.displacement(last);
  const dm::BlowSignals set = dm::condition(r, p);
  EXPECT_NEAR(set.displacement(last), *p.finalSet_m, 2e-5);
  EXPECT_LT((set.velocity - sound.velocity).cwiseAbs().maxCoeff(), 0.01 * sound.velocity.maxCoeff());

  // The default changes nothing.
  EXPECT_EQ(dm::condition(r).velocity, drifted.velocity);
  EXPECT_EQ(drifted.zeroLineShift_mps2, 0.0);
}

TEST(DriftCorrection, StrainZeroAfterTheBlowTakesTheForceZeroFromTheRecordEnd) {
  dm::Record r = pulseRecord();
  const dm::BlowSignals sound = dm::condition(r);
  const double offset = 25e3;  // N on both strain channels, over the whole record
  for (Eigen::VectorXd& ch : r.force_N) ch.array() += offset;
  const dm::BlowSignals offsetBlow = dm::condition(r);
  EXPECT_NEAR(offsetBlow.precompression_N, offset, 1.0) << "without the option the offset reads as S_p";
  dm::ConditioningParams p;
  p.strainZeroAfterBlow = true;
  const dm::BlowSignals fixed = dm::condition(r, p);
  EXPECT_NEAR(fixed.forceZero_N, offset, 1e-6 * offset);
  EXPECT_NEAR(fixed.precompression_N, sound.precompression_N, 1.0);
  EXPECT_LT((fixed.force - sound.force).cwiseAbs().maxCoeff(), 1e-6 * sound.force.maxCoeff());
}

TEST(DriftCorrection, ReplayFactorsScaleTheirChannelAndWarnOutsideThreePercent) {
  dm::Record r = pulseRecord();
  r.force_N[1] *= 1.1;  // strain gauge 2 reads 10 % high
  dm::ConditioningParams p;
  p.forceCalibration = {1.0, 1.0 / 1.1};
  const dm::BlowSignals fixed = dm::condition(r, p);
  const dm::BlowSignals sound = dm::condition(pulseRecord());
  EXPECT_LT((fixed.force - sound.force).cwiseAbs().maxCoeff(), 1e-9 * sound.force.maxCoeff());

  dm::ScreenOptions so;
  so.conditioning = p;
  const dm::QualityReport rep = dm::QualityScreen().screen(r, fixed, so);
  const dm::QualityCheck* cal = rep.find("calibration");
  ASSERT_NE(cal, nullptr);
  EXPECT_EQ(cal->status, dm::QualityStatus::Warn) << cal->message;
  EXPECT_NEAR(cal->value, 1.0 / 1.1, 1e-12);
  EXPECT_NE(cal->message.find("F2"), std::string::npos) << cal->message;
  // Within 0.97 .. 1.03: pass, and the report says which factors were used.
  so.conditioning.forceCalibration = {1.0, 0.98};
  const dm::QualityReport small = dm::QualityScreen().screen(r, dm::condition(r, so.conditioning), so);
  EXPECT_EQ(small.find("calibration")->status, dm::QualityStatus::Pass);
  EXPECT_NE(small.find("calibration")->message.find("F2 x 0.980"), std::string::npos);
  // No factors: pass.
  EXPECT_EQ(dm::QualityScreen().screen(r, dm::condition(r)).find("calibration")->status, dm::QualityStatus::Pass);
}

TEST(DriftCorrection, BadOptionsAreRejectedWithTheReason) {
  const dm::Record r = pulseRecord();
  dm::ConditioningParams p;
  p.zeroLine = dm::ZeroLine::FinalSet;
  EXPECT_THROW((void)dm::condition(r, p), std::invalid_argument);  // no set
  p = {};
  p.forceCalibration = {1.0};  // two channels
  try {
    (void)dm::condition(r, p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1 given for 2 channels"), std::string::npos) << e.what();
  }
  p = {};
  p.motionCalibration = {1.0, -1.0};
  EXPECT_THROW((void)dm::condition(r, p), std::invalid_argument);
  EXPECT_THROW((void)dm::parseZeroLine("linear"), std::invalid_argument);
  nlohmann::json j{{"zero_line", "sideways"}};
  dm::ConditioningParams q;
  try {
    dm::driftOptionsFromJson(j, q, "blows[0].conditioning");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("blows[0].conditioning"), std::string::npos) << e.what();
  }
}

TEST(DriftCorrection, TheOptionsAreSavedInTheProject) {
  dm::Project project;
  project.name = "drift";
  dm::ProjectBlow b;
  b.record = pulseRecord();
  const std::filesystem::path dir = dm::test::tempRoot() / "drift-project";
  std::filesystem::create_directories(dir);
  b.recordPath = (dir / "missing.csv").string();  // the embedded copy is read back
  b.zeroLine = dm::ZeroLine::FinalSet;
  b.finalSet_m = 4.2e-3;
  b.strainZeroAfterBlow = true;
  b.forceCalibration = {1.0, 0.985};
  b.motionCalibration = {1.02, 1.0};
  project.blows.push_back(b);
  const std::string path = (dir / "drift.dmproj").string();
  dm::ProjectFile::write(project, path);
  const dm::Project back = dm::ProjectFile::read(path);
  ASSERT_EQ(back.blows.size(), 1u);
  const dm::ProjectBlow& o = back.blows[0];
  EXPECT_EQ(o.zeroLine, dm::ZeroLine::FinalSet);
  ASSERT_TRUE(o.finalSet_m);
  EXPECT_DOUBLE_EQ(*o.finalSet_m, 4.2e-3);
  EXPECT_TRUE(o.strainZeroAfterBlow);
  EXPECT_EQ(o.forceCalibration, b.forceCalibration);
  EXPECT_EQ(o.motionCalibration, b.motionCalibration);
  EXPECT_EQ(o.conditioning().zeroLine, dm::ZeroLine::FinalSet);
  // A blow without corrections writes no "conditioning" object.
  project.blows[0] = dm::ProjectBlow{};
  project.blows[0].record = pulseRecord();
  project.blows[0].recordPath = b.recordPath;
  dm::ProjectFile::write(project, path);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_FALSE(j["blows"][0].contains("conditioning"));
  EXPECT_GE(j["version"], 5);  // conditioning came with schema 5
}

// The acceptance: data/faults/accel_zero_shift_*; the reference is the same model (pile, soil, hammer,
// seed and so noise) generated without its fault. Generated by the generator's lumped chain, matched with
// the characteristics model (no inverse crime).
TEST(DriftCorrection, AfterTheZeroLineCorrectionTheCapacityOfAnAccelerometerShiftRecordIsWithinFivePercent) {
  std::printf("\n%-28s %12s %12s %12s %9s\n", "record", "no fault kN", "shifted kN", "corrected kN", "diff");
  for (const char* name : {"accel_zero_shift_conc16", "accel_zero_shift_hp12"}) {
    std::ifstream in(dm::test::sourcePath(std::string("data/faults/models/") + name + ".json"));
    nlohmann::json model = nlohmann::json::parse(in);
    const dm::Record faulty =
        dm::RecordReader().readFile(dm::test::sourcePath(std::string("data/faults/") + name + ".csv"));
    model.erase("faults");
    const dm::Record sound = dm::RecordGenerator(dm::SynthModel::fromJson(model)).generate().record;
    dm::MatchRequest req;
    req.elements = 10;
    const double reference = dm::matchBlow(dm::condition(sound), req).solution.capacity();
    const double uncorrected = dm::matchBlow(dm::condition(faulty), req).solution.capacity();
    dm::ConditioningParams p;
    p.zeroLine = dm::ZeroLine::VelocityZeroAtEnd;
    const double corrected = dm::matchBlow(dm::condition(faulty, p), req).solution.capacity();
    std::printf("%-28s %12.1f %12.1f %12.1f %+8.1f%%\n", name, reference / 1e3, uncorrected / 1e3, corrected / 1e3,
                100.0 * (corrected / reference - 1.0));
    EXPECT_NEAR(corrected / reference, 1.0, 0.05) << name;
  }
}

}  // namespace
