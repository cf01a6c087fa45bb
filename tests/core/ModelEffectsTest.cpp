// The effect catalogue (core/diagnose/ModelEffects), the forward model with effects, the hidden effects of
// the generator and the disagreement windows, against hand-computed values.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "diagnose/DisagreementWindow.h"
#include "diagnose/EffectExtension.h"
#include "diagnose/ModelEffects.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"

namespace {

TEST(ModelEffects, TheCatalogueHasTheIssuesNamesAndParameters) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"signal_lag", {"tau"}},     {"damping_drop", {"r"}},
      {"unloading_quake", {"C"}},  {"hardening", {"h"}},
      {"toe_gap", {"g"}},          {"impedance_change", {"x", "ratio"}},
      {"smith_damping", {}},       {"radiation_damping", {"mass_ratio", "support"}},
      {"residual_force", {"rho"}}, {"plug", {"mass", "damping"}}};
  ASSERT_EQ(dm::effectCatalogue().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const dm::EffectInfo& e = dm::effectCatalogue()[i];
    EXPECT_EQ(e.name, expected[i].first);
    EXPECT_EQ(dm::parseEffectKind(e.name), e.kind);
    EXPECT_FALSE(e.description.empty());
    ASSERT_EQ(e.parameters.size(), expected[i].second.size()) << e.name;
    for (std::size_t k = 0; k < e.parameters.size(); ++k) EXPECT_EQ(e.parameters[k].name, expected[i].second[k]);
  }
  try {
    (void)dm::parseEffectKind("toe-gap");
    FAIL();
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("known: signal_lag, damping_drop"), std::string::npos) << ex.what();
  }
  // Bounds of the issue's table: r in [0, 1), C in (0, 1], h >= 0, g >= 0, ratio > 0.
  dm::ModelEffect bad{dm::EffectKind::UnloadingQuake, {0.0}};
  EXPECT_THROW(bad.validate(10.0), std::invalid_argument);
  bad = {dm::EffectKind::DampingDrop, {1.0}};
  EXPECT_THROW(bad.validate(10.0), std::invalid_argument);
  bad = {dm::EffectKind::ImpedanceChange, {12.0, 1.2}};  // below the toe of a 10 m pile
  EXPECT_THROW(bad.validate(10.0), std::invalid_argument);
  EXPECT_NO_THROW((dm::ModelEffect{dm::EffectKind::ImpedanceChange, {6.0, 1.2}}.validate(10.0)));
}

TEST(ModelEffects, ImpedanceChangeScalesEaOverCBelowTheDepth) {
  const dm::PileModel nominal = dm::PileModel::uniform(20.0, 0.01, 2.1e11, 7850.0);
  dm::ModelEffects e;
  e.add({dm::EffectKind::ImpedanceChange, {7.5, 0.6}});
  const dm::PileModel p = e.pile(nominal);
  ASSERT_EQ(p.segments().size(), 2u);
  EXPECT_DOUBLE_EQ(p.segments()[0].length_m, 7.5);
  EXPECT_DOUBLE_EQ(p.segments()[1].length_m, 12.5);
  EXPECT_NEAR(p.segments()[1].impedance(), 0.6 * nominal.impedanceAtTop(), 1e-9 * nominal.impedanceAtTop());
  EXPECT_DOUBLE_EQ(p.impedanceAtTop(), nominal.impedanceAtTop());
  EXPECT_NEAR(p.travelTime(), nominal.travelTime(), 1e-15);
  EXPECT_NEAR(p.mass(), nominal.mass() * (7.5 + 0.6 * 12.5) / 20.0, 1e-9 * nominal.mass());
}

TEST(ModelEffects, LawParametersCarryEachEffect) {
  dm::SoilParameters mesh = dm::SoilParameters::zeros(3);
  mesh.ultimate_N << 10e3, 30e3, 60e3;
  mesh.quake_m.setConstant(2.5e-3);
  mesh.damping_Nspm << 1e3, 2e3, 5e3;
  dm::ModelEffects e;
  e.add({dm::EffectKind::ToeGap, {2e-3}});
  e.add({dm::EffectKind::ResidualForce, {0.5}});
  e.add({dm::EffectKind::RadiationDamping, {2.0, 3.0}});
  const dm::ExtendedSoilParams skin = e.lawParameters(mesh, 1, 100.0, 250.0);
  const dm::ExtendedSoilParams toe = e.lawParameters(mesh, 2, 100.0, 250.0);
  EXPECT_EQ(skin.gap_m, 0.0);
  EXPECT_EQ(toe.gap_m, 2e-3);
  EXPECT_DOUBLE_EQ(toe.initialForce_N, 30e3);                  // rho S_toe
  EXPECT_DOUBLE_EQ(skin.initialForce_N, -30e3 * 30e3 / 40e3);  // balanced by the skin in proportion to S0
  EXPECT_DOUBLE_EQ(skin.soilMass_kg, 200.0);
  EXPECT_DOUBLE_EQ(skin.supportDamping_Nspm, 3.0 * 100.0 * 250.0);
  EXPECT_EQ(toe.soilMass_kg, 0.0);
}

// signal_lag: the forward model compares F(t - tau); with tau a whole number of solver steps the lagged
// force is the unlagged one shifted by those steps.
TEST(ModelEffects, SignalLagShiftsTheComputedForce) {
  const dm::BlowSignals blow = dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/steel10_toe.csv")));
  const dm::ForwardModel fm(blow, {});
  dm::SoilParameters soil = dm::SoilParameters::zeros(10);
  soil.ultimate_N.tail(9).setConstant(50e3);
  soil.quake_m.setConstant(2.5e-3);
  soil.damping_Nspm.tail(9).setConstant(20e3);
  const double dtSample = fm.time()(1) - fm.time()(0);
  dm::ModelEffects lag;
  lag.add({dm::EffectKind::SignalLag, {3.0 * dtSample}});
  const Eigen::VectorXd f0 = dm::EffectExtension::simulateForce(fm, soil, {});
  const Eigen::VectorXd f1 = dm::EffectExtension::simulateForce(fm, soil, lag);
  for (Eigen::Index k = 3; k < f0.size(); ++k) ASSERT_NEAR(f1(k), f0(k - 3), 1e-6 * f0.cwiseAbs().maxCoeff()) << k;
}

// The doctor's zero-line nuisance: the last unknown (in units of its bound) drives the pile with the
// measured acceleration plus the offset, as a record whose accelerometer zero is that much off.
TEST(ModelEffects, ZeroLineUnknownDrivesThePileWithTheShiftedAcceleration) {
  const dm::BlowSignals blow = dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/steel10_toe.csv")));
  dm::BlowSignals shifted = blow;
  shifted.acceleration.array() += 3.0;
  const dm::ForwardModel fm(blow, {});
  const dm::ForwardModel fmShifted(shifted, {});
  dm::SoilParameters soil = dm::SoilParameters::zeros(10);
  soil.ultimate_N.tail(9).setConstant(50e3);
  soil.quake_m.setConstant(2.5e-3);
  soil.damping_Nspm.tail(9).setConstant(20e3);
  const dm::EffectExtension ext(fm, {}, {}, 5.0);
  ASSERT_EQ(ext.size(), 1);
  EXPECT_DOUBLE_EQ(ext.lower()(0), -1.0);
  EXPECT_DOUBLE_EQ(ext.upper()(0), 1.0);
  const Eigen::VectorXd x = ext.unknowns({}, 3.0);
  EXPECT_DOUBLE_EQ(ext.zeroLine(x), 3.0);
  EXPECT_DOUBLE_EQ(ext.zeroLine(ext.unknowns({}, 9.0)), 5.0);  // clamped to the bound
  const Eigen::VectorXd f1 = ext.simulateForce(soil, x);
  const Eigen::VectorXd f2 = fmShifted.simulateForce(fmShifted.soilModel(soil));
  const Eigen::VectorXd f0 = fm.simulateForce(fm.soilModel(soil));
  ASSERT_EQ(f1.size(), f2.size());
  EXPECT_LT((f1 - f2).cwiseAbs().maxCoeff(), 1e-9 * f2.cwiseAbs().maxCoeff());
  EXPECT_GT((f1 - f0).cwiseAbs().maxCoeff(), 1e3);  // 3 m/s^2 drifts the force by kN within the window
  EXPECT_THROW(dm::EffectExtension(fm, {}, {}, -1.0), std::invalid_argument);
}

nlohmann::json plainModel() {
  return nlohmann::json::parse(std::ifstream(dm::test::sourcePath("data/doctor/models/none_steel18.json")));
}

// The generator hides the effect: the record carries no trace of it, the truth names it; signal_lag
// delays the force channels by tau (noise off, tau = 2 samples: an exact shift).
TEST(ModelEffects, GeneratorHidesTheSignalLagInTheForceChannels) {
  nlohmann::json m = plainModel();
  m["record"]["force_noise"] = 0.0;
  m["record"]["accel_noise"] = 0.0;
  const dm::SynthResult plain = dm::RecordGenerator(dm::SynthModel::fromJson(m)).generate();
  m["effects"] = nlohmann::json::array({{{"name", "signal_lag"}, {"tau", 2.0 / 20000.0}}});
  const dm::SynthResult lagged = dm::RecordGenerator(dm::SynthModel::fromJson(m)).generate();
  ASSERT_EQ(plain.record.force_N[0].size(), lagged.record.force_N[0].size());
  for (Eigen::Index j = 2; j < plain.record.force_N[0].size(); ++j)
    ASSERT_NEAR(lagged.record.force_N[0](j), plain.record.force_N[0](j - 2), 1e-6) << j;
  EXPECT_EQ(lagged.record.motion[0], plain.record.motion[0]);
  for (const auto& [key, value] : lagged.record.extraMetadata) {
    EXPECT_EQ(key.find("effect"), std::string::npos);
    EXPECT_EQ(value.find("signal_lag"), std::string::npos);
  }
  ASSERT_EQ(lagged.truth.effects.size(), 1u);
  EXPECT_EQ(lagged.truth.effects[0]["name"], "signal_lag");
}

TEST(ModelEffects, GeneratorRefusesEffectsItCannotHide) {
  nlohmann::json m = plainModel();
  m["effects"] = nlohmann::json::array({{{"name", "residual_force"}, {"rho", 0.3}}});
  try {
    (void)dm::SynthModel::fromJson(m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not available in the generator"), std::string::npos) << e.what();
  }
}

// A bump of the error at a known time gives one window there, mapped to its meaning on the pile.
TEST(DisagreementWindows, FindTheBumpAndMapItToThePile) {
  const int n = 2000;
  const double dt = 1e-5;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, dt * (n - 1));
  dm::MatchWindows w;
  w.tm = 1e-3;
  w.travelTime = 4e-3;
  w.elements = 10;
  w.analysisEnd = t(n - 1);
  w.tf = t(n - 1);
  const double L = 20.0;
  auto check = [&](double t0, dm::WindowRegion region, double depth) {
    Eigen::VectorXd computed = Eigen::VectorXd::Constant(n, 1e6);
    Eigen::VectorXd measured = computed;
    for (int k = 0; k < n; ++k) measured(k) += 50e3 * std::exp(-0.5 * std::pow((t(k) - t0) / 0.3e-3, 2));
    double threshold = 0.0;
    const auto found = dm::locateDisagreement(t, measured, computed, w, L, 1e3, {}, &threshold);
    EXPECT_DOUBLE_EQ(threshold, 0.01 * 1.05e6);  // the floor: 1 % of max F (noise is small)
    ASSERT_EQ(found.size(), 1u) << t0;
    EXPECT_LT(found[0].from_s, t0);
    EXPECT_GT(found[0].to_s, t0);
    EXPECT_NEAR(found[0].peak_s, t0, 2 * dt);
    EXPECT_EQ(found[0].region, region) << t0;
    EXPECT_GT(found[0].meanError_N, 0.0);
    if (region == dm::WindowRegion::Skin) {
      EXPECT_NEAR(found[0].depth_m, depth, 0.1);
    }
  };
  check(0.6e-3, dm::WindowRegion::Signals, 0.0);
  check(1e-3 + 3e-3, dm::WindowRegion::Skin, 0.5 * L * 3e-3 / 4e-3);  // x = c (t - t_m)/2 = L (t - t_m)/(2 L/c)
  check(1e-3 + 8e-3, dm::WindowRegion::Toe, 0.0);
  check(1e-3 + 11e-3, dm::WindowRegion::Unloading, 0.0);
}

}  // namespace

// Issue #20: the doctor's words follow the user's units (a toe gap in inches, a depth in feet in US mode).
TEST(ModelEffects, EffectValuesAreWordedInTheRequestedUnits) {
  dm::EffectParameter gap;
  gap.name = "g";
  gap.unit = "m";
  EXPECT_EQ(dm::formatEffectValue(0.002, gap), "2 mm");
  EXPECT_EQ(dm::formatEffectValue(0.002, gap, dm::units::System::US), "0.0787 in");
  EXPECT_EQ(dm::formatEffectValue(12.0, gap, dm::units::System::US), "39.4 ft");
  EXPECT_EQ(dm::formatEffectValue(12.0, gap), "12 m");
  dm::EffectParameter force;
  force.name = "F";
  force.unit = "N";
  EXPECT_EQ(dm::formatEffectValue(250e3, force), "250 kN");
  EXPECT_EQ(dm::formatEffectValue(250e3, force, dm::units::System::US), "56.2 kip");
  dm::EffectParameter lag;
  lag.name = "tau";
  lag.unit = "s";
  EXPECT_EQ(dm::formatEffectValue(0.187e-3, lag, dm::units::System::US), "0.187 ms");
}
