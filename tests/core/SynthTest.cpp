// Synthetic record generator (core/synth) and the bundled data/ records (the simulate command: CliSimulateTest.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "BundledData.h"
#include "TestHelpers.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "record/RecordWriter.h"
#include "solver/FreePile.h"
#include "synth/PrecompressionRamp.h"
#include "synth/RecordGenerator.h"

namespace {

using nlohmann::json;

// F-60 steel pipe (thesis Table B.2): 60.5 ft, 9.82 in^2, E = 30e6 psi, c = 17,000 ft/s; Link-Belt 440
// weights and cushion from Table B.1 without the pile cushion.
json baseModel() {
  return json::parse(R"({
    "name": "test blow", "blow": "T1", "seed": 7, "units": "si",
    "pile": {"segments": [{"length_ft": 60.5, "area_in2": 9.82, "modulus_psi": 30.0e6, "wave_speed_ftps": 17000.0}],
             "elements": 100},
    "hammer": {"ram_weight_kip": 4.71, "impact_velocity_ftps": 9.6,
               "cushion": {"stiffness_kippin": 9300.0, "restitution": 0.8}, "helmet_weight_kip": 1.10},
    "precompression": {"force_kip": 40.0, "ramp_Lc": 10.0},
    "soil": {"shaft": {"ultimate_kip": 140.0, "shape": "triangular", "quake_in": 0.1, "damping_Z": 0.15},
             "toe": {"ultimate_kip": 102.0, "quake_in": 0.1, "damping_Z": 0.25}},
    "effects": []
  })");
}

json toeOnlyModel() {
  json j = baseModel();
  j["soil"] = json::parse(R"({"toe": {"ultimate_kN": 900.0, "quake_mm": 2.5, "damping_Z": 0.4}})");
  return j;
}

dm::SynthResult generate(const json& j) { return dm::RecordGenerator(dm::SynthModel::fromJson(j)).generate(); }

int impactIndex(const dm::SynthResult& r) {
  return static_cast<int>(std::lround(r.truth.impactTime_s * r.record.samplingRate()));
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Synth, SameSeedGivesIdenticalRecordsDifferentSeedDifferentNoise) {
  const auto a = generate(baseModel());
  const auto b = generate(baseModel());
  json j = baseModel();
  j["seed"] = 8;
  const auto c = generate(j);
  ASSERT_EQ(a.record.force_N.size(), 2u);
  ASSERT_EQ(a.record.motion.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.record.force_N[k], b.record.force_N[k]);
    EXPECT_EQ(a.record.motion[k], b.record.motion[k]);
    EXPECT_NE(a.record.force_N[k], c.record.force_N[k]);
    EXPECT_NE(a.record.motion[k], c.record.motion[k]);
  }
  // The seed changes only the noise, never the blow.
  EXPECT_EQ(a.signals.force_N, c.signals.force_N);
  std::ostringstream sa, sb;
  dm::RecordWriter().write(a.record, sa);
  dm::RecordWriter().write(b.record, sb);
  EXPECT_EQ(sa.str(), sb.str());
  EXPECT_EQ(a.truth.toJson().dump(), b.truth.toJson().dump());
}

TEST(Synth, ChannelsCarryTheirGainsAndTheDocumentedNoiseLevel) {
  const auto r = generate(baseModel());
  const dm::SynthRecordParams p;  // defaults, the model does not change them
  const double maxF = r.signals.force_N.cwiseAbs().maxCoeff();
  const double maxA = r.signals.acceleration_mps2.cwiseAbs().maxCoeff();
  const double n = static_cast<double>(r.record.sampleCount());
  for (std::size_t k = 0; k < 2; ++k) {
    const Eigen::VectorXd eF = r.record.force_N[k] - p.forceGains[k] * r.signals.force_N;
    const Eigen::VectorXd eA =
        (r.record.motion[k] - p.accelGains[k] * r.signals.acceleration_mps2).array() - p.accelOffsets_mps2[k];
    EXPECT_NEAR(eF.mean(), 0.0, 4.0 * p.forceNoise * maxF / std::sqrt(n));
    EXPECT_TRUE(dm::test::relClose(std::sqrt(eF.squaredNorm() / n), p.forceNoise * maxF, 0.1));
    EXPECT_TRUE(dm::test::relClose(std::sqrt(eA.squaredNorm() / n), p.accelNoise * maxA, 0.1));
  }
  EXPECT_NE(p.forceGains[0], p.forceGains[1]);
}

TEST(Synth, ModelJsonRoundTripGivesTheSameBlow) {
  const dm::SynthModel m = dm::SynthModel::fromJson(baseModel());
  const dm::SynthModel back = dm::SynthModel::fromJson(m.toJson());
  const auto a = dm::RecordGenerator(m).generate();
  const auto b = dm::RecordGenerator(back).generate();
  EXPECT_EQ(a.record.force_N[0], b.record.force_N[0]);
  EXPECT_EQ(a.record.motion[1], b.record.motion[1]);
  EXPECT_DOUBLE_EQ(a.truth.totalUltimate_N, b.truth.totalUltimate_N);
}

TEST(Synth, ForceEqualsImpedanceTimesVelocityBefore2LcWithoutUpperFriction) {
  const auto r = generate(toeOnlyModel());
  const auto& s = r.signals;
  const double Z = r.truth.pile.impedanceAtTop();
  const double Sp = r.truth.precompression_N;
  const double maxF = s.force_N.maxCoeff();
  const double t0 = r.truth.impactTime_s;
  const double t2L = t0 + 2.0 * r.truth.pile.travelTime();
  int checked = 0;
  for (int i = 0; i < s.time_s.size(); ++i) {
    if (s.time_s(i) < t0 || s.time_s(i) > t2L - 0.1e-3) continue;
    EXPECT_LE(std::fabs(s.force_N(i) - Sp - Z * s.velocity_mps(i)), 0.03 * maxF) << "t = " << s.time_s(i);
    ++checked;
  }
  EXPECT_GT(checked, 100);
  // Once the toe reflection is back, they part.
  double maxDiff = 0.0;
  for (int i = 0; i < s.time_s.size(); ++i)
    if (s.time_s(i) > t2L && s.time_s(i) < t2L + 2.0 * r.truth.pile.travelTime())
      maxDiff = std::max(maxDiff, std::fabs(s.force_N(i) - Sp - Z * s.velocity_mps(i)));
  EXPECT_GT(maxDiff, 0.1 * maxF);
}

// The pile below the gauges is L long in both generator pile models: on a free pile (no soil, no S_p)
// the gauge force follows A3.18 from the gauge velocity with the true 2L/c. The effective 2L/c is the one
// that fits best (scanned in 0.25 us steps). Regression: the lumped chain started L/n above the gauges,
// so its pile was L + dx/2 long and every round trip came 13 us late at 300 elements.
double fittedTwoLoverCShift(const std::string& pileModel, int elements) {
  json j = baseModel();
  j["pile"]["elements"] = elements;
  j["pile_model"] = pileModel;
  j["soil"] = json::parse(R"({"toe": {"ultimate_kN": 0.0}})");
  j["precompression"] = json::parse(R"({"force_kN": 0.0})");
  j["record"] = json::parse(R"({"sampling_Hz": 50000, "force_noise": 0.0, "accel_noise": 0.0})");
  const auto r = generate(j);
  const auto& s = r.signals;
  const double Z = r.truth.pile.impedanceAtTop();
  const double twoLc = 2.0 * r.truth.pile.travelTime();
  const int i0 = impactIndex(r);
  const Eigen::Index n = s.time_s.size() - i0;
  const Eigen::VectorXd t = s.time_s.tail(n).array() - r.truth.impactTime_s;
  const Eigen::VectorXd v = s.velocity_mps.tail(n);
  const Eigen::VectorXd f = s.force_N.tail(n);
  double best = 0.0, bestRms = 1e300;
  for (double shift = -30e-6; shift <= 30e-6; shift += 0.25e-6) {
    const Eigen::VectorXd ff = dm::freePileForce(t, v, Z, twoLc + shift);
    double sum = 0.0;
    int count = 0;
    for (Eigen::Index k = 0; k < n && t(k) <= 2.0 * twoLc; ++k, ++count) sum += std::pow(f(k) - ff(k), 2);
    const double rms = std::sqrt(sum / count);
    if (rms < bestRms) {
      bestRms = rms;
      best = shift;
    }
  }
  std::printf("%s generator, %d elements: best-fitting 2L/c is %+.2f us off, RMS %.4f of max F\n", pileModel.c_str(),
              elements, best * 1e6, bestRms / f.maxCoeff());
  return best;
}

TEST(Synth, PileBelowTheGaugesIsLLongInBothPileModels) {
  EXPECT_LE(std::fabs(fittedTwoLoverCShift("lumped", 300)), 2e-6);
  EXPECT_LE(std::fabs(fittedTwoLoverCShift("characteristics", 300)), 1e-6);
}

TEST(Synth, PileReceivesNoMoreEnergyThanTheRamAndPrecompressionSupply) {
  for (const json& j : {baseModel(), toeOnlyModel()}) {
    const auto r = generate(j);
    const auto& s = r.signals;
    const int i0 = impactIndex(r);
    double energy = 0.0;  // trapezoid integral of F v at the gauges from impact on
    for (int i = i0; i + 1 < s.time_s.size(); ++i)
      energy += 0.5 * (s.force_N(i) * s.velocity_mps(i) + s.force_N(i + 1) * s.velocity_mps(i + 1)) *
                (s.time_s(i + 1) - s.time_s(i));
    const double supplied = r.truth.ramEnergy_J + r.precompressionWork_J;
    EXPECT_LT(energy, supplied);
    EXPECT_GT(energy, 0.5 * r.truth.ramEnergy_J);  // the cushion and helmet do not swallow most of it
    EXPECT_GT(r.precompressionWork_J, 0.0);
  }
}

TEST(Synth, GaugeForceEqualsPrecompressionJustBeforeImpact) {
  const auto r = generate(baseModel());
  const int i0 = impactIndex(r);
  const double Sp = r.truth.precompression_N;
  EXPECT_TRUE(dm::test::relClose(r.signals.force_N(i0 - 1), Sp, 0.01));
  EXPECT_TRUE(dm::test::relClose(r.signals.force_N(i0), Sp, 0.01));
  // The averaged noisy channels over the last ms before impact say the same.
  const int w = static_cast<int>(1.0e-3 * r.record.samplingRate());
  const double mean =
      0.5 * (r.record.force_N[0].segment(i0 - w, w).mean() + r.record.force_N[1].segment(i0 - w, w).mean());
  EXPECT_TRUE(dm::test::relClose(mean, Sp, 0.01));
  // The soil carries S_p statically: the pile has settled, and barely moves at impact.
  EXPECT_GT(r.truth.precompressionDisplacement_m, 0.0);
  EXPECT_LT(std::fabs(r.signals.velocity_mps(i0)), 0.01 * r.truth.maxTopVelocity_mps);
}

TEST(Synth, ForceStartsRisingAtTheTruthImpactTime) {
  for (const json& j : {baseModel(), toeOnlyModel()}) {
    const auto r = generate(j);
    const auto& s = r.signals;
    const double Sp = r.truth.precompression_N;
    const double rise = s.force_N.maxCoeff() - Sp;
    const int i0 = impactIndex(r);
    const int after = static_cast<int>(std::lround(0.1e-3 * r.record.samplingRate()));  // 0.1 ms
    // Flat at S_p up to impact, clearly rising 0.1 ms later.
    EXPECT_LT((s.force_N.head(i0 + 1).array() - Sp).abs().maxCoeff(), 0.002 * rise);
    EXPECT_GT(s.force_N(i0 + after) - Sp, 0.005 * rise);
    // Conditioning's detector on the noisy record agrees within 0.1 ms.
    const double detected = dm::condition(r.record).impactTime_s;
    EXPECT_NEAR(detected, r.truth.impactTime_s, 0.1e-3);
  }
}

TEST(Synth, PrecompressionRampShapesEndAtSpAndTheGaugeFollowsThem) {
  for (const dm::RampShape shape :
       {dm::RampShape::Cycloidal, dm::RampShape::Linear, dm::RampShape::Exponential, dm::RampShape::Compression}) {
    SCOPED_TRACE(dm::toString(shape));
    EXPECT_EQ(dm::parseRampShape(dm::toString(shape)), shape);
    EXPECT_EQ(dm::rampFraction(shape, 0.0), 0.0);
    EXPECT_EQ(dm::rampFraction(shape, 1.0), 1.0);
    for (double s = 0.05; s < 1.0; s += 0.05) EXPECT_GT(dm::rampFraction(shape, s), dm::rampFraction(shape, s - 0.05));
    json j = baseModel();
    j["precompression"]["shape"] = dm::toString(shape);
    j["record"] = {{"force_noise", 0.0}, {"accel_noise", 0.0}};
    const auto r = generate(j);
    const double Sp = r.truth.precompression_N;
    // The ramp lasts at least the shape's minimum number of periods (the cycloidal one as before).
    EXPECT_GE(r.truth.precompressionRamp_s, 10.0 * r.truth.pile.travelTime() * (1.0 - 1e-12));
    // The gauge force follows S_p f(s) before impact and is S_p at impact (static equilibrium).
    const int i0 = impactIndex(r);
    EXPECT_NEAR(r.signals.force_N(i0), Sp, 0.002 * Sp);
    for (int i = 0; i < i0; ++i) {
      const double s = 1.0 + (r.signals.time_s(i) - r.truth.impactTime_s) / r.truth.precompressionRamp_s;
      EXPECT_NEAR(r.signals.force_N(i), Sp * dm::rampFraction(shape, s), 0.005 * Sp) << i;
    }
    // The canonical JSON names the shape only when it is not the default; it round-trips.
    const dm::SynthModel m = dm::SynthModel::fromJson(j);
    EXPECT_EQ(m.toJson()["precompression"].contains("shape"), shape != dm::RampShape::Cycloidal);
    EXPECT_EQ(dm::SynthModel::fromJson(m.toJson()).precompressionRampShape, shape);
  }
  EXPECT_EQ(dm::minimumRampPeriods(dm::RampShape::Cycloidal), 6.0);
  EXPECT_GT(dm::minimumRampPeriods(dm::RampShape::Compression), 20.0);
  json bad = baseModel();
  bad["precompression"]["shape"] = "sinusoidal";
  try {
    (void)dm::SynthModel::fromJson(bad);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("precompression.shape"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cycloidal, linear, exponential, compression"), std::string::npos) << e.what();
  }
}

TEST(Synth, PerSegmentSoilSumsToTheTotals) {
  const auto r = generate(baseModel());
  const auto& t = r.truth;
  double shaft = 0.0, dSkin = 0.0, prevDepth = 0.0, prevUlt = -1.0;
  int toes = 0;
  for (const auto& e : t.soil) {
    if (e.toe) {
      ++toes;
      EXPECT_DOUBLE_EQ(e.depth_m, t.pile.length());
      continue;
    }
    EXPECT_GT(e.depth_m, prevDepth);
    EXPECT_GT(e.ultimate_N, prevUlt);  // triangular: grows with depth
    prevDepth = e.depth_m;
    prevUlt = e.ultimate_N;
    shaft += e.ultimate_N;
    dSkin += e.damping_Nspm;
  }
  EXPECT_EQ(toes, 1);
  EXPECT_EQ(static_cast<int>(t.soil.size()), 101);
  EXPECT_TRUE(dm::test::relClose(shaft, 140.0 * dm::units::kip, 1e-12));
  EXPECT_TRUE(dm::test::relClose(t.toeUltimate_N, 102.0 * dm::units::kip, 1e-12));
  EXPECT_TRUE(dm::test::relClose(t.totalUltimate_N, 242.0 * dm::units::kip, 1e-12));
  EXPECT_TRUE(dm::test::relClose(dSkin, 0.15 * t.pile.impedanceAtTop(), 1e-12));
  EXPECT_DOUBLE_EQ(t.dynamicShear_N(), t.capacity_N() - 40.0 * dm::units::kip);
  // Triangular: the lowest element carries (2n - 1) / n^2 of the shaft.
  EXPECT_TRUE(dm::test::relClose(t.soil[99].ultimate_N, shaft * 199.0 / 10000.0, 1e-12));
}

TEST(Synth, ToeReactionIsNeverTensionAndNeverAboveUltimatePlusDamping) {
  const auto r = generate(toeOnlyModel());
  const auto& s = r.signals;
  const double S0 = 900.0e3;
  const double maxD = s.toeDamping_N.maxCoeff();
  EXPECT_TRUE(dm::test::relClose(r.truth.maxDamping_N, maxD, 0.05));  // the only damper
  const Eigen::VectorXd R = s.toeStatic_N + s.toeDamping_N;
  EXPECT_GE(R.minCoeff(), 0.0);
  EXPECT_LE(R.maxCoeff(), S0 + maxD + 1e-6);
  EXPECT_GE(s.toeDamping_N.minCoeff(), 0.0);
  EXPECT_NEAR(s.toeStatic_N.maxCoeff(), S0, 1e-6 * S0);  // the blow does fail the toe
  EXPECT_GT(r.truth.finalTopDisplacement_m, 0.0);        // permanent set
}

TEST(Synth, MomentumOfThePileFollowsGaugeForceMinusSoilResistance) {
  // Newton for the pile below the gauges: p(t) - p(t_0) = integral of (F - sum R) dt; without soil,
  // the gauge impulse alone. Checks the gauge position, the force sign and the soil coupling.
  json free = baseModel();
  free.erase("precompression");
  free["soil"] = json::object();
  for (const json& j : {baseModel(), free}) {
    const auto r = generate(j);
    const auto& s = r.signals;
    const int i0 = impactIndex(r);
    const double pMax = s.pileMomentum_Ns.cwiseAbs().maxCoeff();
    double impulse = 0.0;
    for (int i = i0; i + 1 < s.time_s.size(); ++i) {
      impulse += 0.5 * (s.force_N(i) - s.soilResistance_N(i) + s.force_N(i + 1) - s.soilResistance_N(i + 1)) *
                 (s.time_s(i + 1) - s.time_s(i));
      ASSERT_NEAR(impulse, s.pileMomentum_Ns(i + 1) - s.pileMomentum_Ns(i0), 0.01 * pMax) << "t = " << s.time_s(i + 1);
    }
    if (r.truth.totalUltimate_N == 0.0) {
      // A free pile keeps the momentum it was given: it is still moving down at the end.
      const double last = s.pileMomentum_Ns(s.pileMomentum_Ns.size() - 1);
      EXPECT_GT(last, 0.3 * pMax);
    }
  }
}

TEST(Synth, NonUniformPileUsesTheTopImpedanceAtTheGauges) {
  json j = toeOnlyModel();
  j["pile"]["segments"] = json::parse(R"([
    {"length_m": 6.0, "area_m2": 0.01, "modulus_GPa": 210.0, "density_kgpm3": 7850.0},
    {"length_m": 9.0, "area_m2": 0.005, "modulus_GPa": 210.0, "density_kgpm3": 7850.0}])");
  const auto r = generate(j);
  const double Z = r.truth.pile.impedanceAtTop();
  EXPECT_TRUE(dm::test::relClose(Z, 210.0e9 * 0.01 / std::sqrt(210.0e9 / 7850.0), 1e-12));
  EXPECT_EQ(r.record.pile.segments().size(), 2u);
  // Up to the return of the reflection from the area change at 6 m, F - S_p = Z v.
  const auto& s = r.signals;
  const double tEnd = r.truth.impactTime_s + 2.0 * 6.0 / std::sqrt(210.0e9 / 7850.0) - 0.1e-3;
  const double maxF = s.force_N.maxCoeff();
  for (int i = 0; i < s.time_s.size(); ++i) {
    if (s.time_s(i) < r.truth.impactTime_s || s.time_s(i) >= tEnd) continue;
    EXPECT_LE(std::fabs(s.force_N(i) - r.truth.precompression_N - Z * s.velocity_mps(i)), 0.03 * maxF);
  }
}

TEST(Synth, BadModelsAreRejectedWithTheReason) {
  auto message = [](const json& j) -> std::string {
    try {
      (void)dm::SynthModel::fromJson(j);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  json typo = baseModel();
  typo["pile"]["segments"][0]["lenght_ft"] = 3.0;
  EXPECT_NE(message(typo).find("pile.segments[0]: unknown key \"lenght_ft\""), std::string::npos) << message(typo);
  json twoUnits = baseModel();
  twoUnits["hammer"]["impact_velocity_mps"] = 3.0;
  EXPECT_NE(message(twoUnits).find("hammer"), std::string::npos);
  json effect = baseModel();
  effect["effects"] = json::array({"toe_gapp"});
  EXPECT_NE(message(effect).find("unknown effect 'toe_gapp' (known: signal_lag"), std::string::npos) << message(effect);
  effect["effects"] = json::array({"toe_gap"});
  EXPECT_NE(message(effect).find("effect 'toe_gap' needs its parameter(s)"), std::string::npos) << message(effect);
  effect["effects"] = json::array({json{{"name", "toe_gap"}, {"gap", 0.002}}});
  EXPECT_NE(message(effect).find("missing number \"g\" (m)"), std::string::npos) << message(effect);
  effect["effects"] = json::array({json{{"name", "damping_drop"}, {"r", 1.5}}});
  EXPECT_NE(message(effect).find("damping_drop: r = 1.5 is outside [0, 0.95]"), std::string::npos) << message(effect);
  json noHammer = baseModel();
  noHammer.erase("hammer");
  EXPECT_NE(message(noHammer).find("missing \"hammer\""), std::string::npos);
  json badE = baseModel();
  badE["hammer"]["cushion"]["restitution"] = 1.5;
  EXPECT_NE(message(badE).find("hammer.cushion"), std::string::npos) << message(badE);
  json coarse = baseModel();
  coarse["pile"]["elements"] = 20;
  EXPECT_NE(message(coarse).find("pile.elements"), std::string::npos);
  json shape = baseModel();
  shape["soil"]["shaft"]["shape"] = "parabolic";
  EXPECT_NE(message(shape).find("unknown shaft shape 'parabolic'"), std::string::npos);
}

TEST(Synth, HammerPresetsCarryTableB1AndExplicitKeysOverrideThem) {
  json j = baseModel();
  j["hammer"] = json::parse(R"({"preset": "link-belt-440", "impact_velocity_ftps": 9.6})");
  const dm::SynthModel lb = dm::SynthModel::fromJson(j);
  EXPECT_TRUE(dm::test::relClose(lb.hammer.ramMass_kg * dm::units::g, 4.71 * dm::units::kip, 1e-12));
  EXPECT_TRUE(dm::test::relClose(lb.hammer.helmetMass_kg * dm::units::g, 1.10 * dm::units::kip, 1e-12));
  EXPECT_TRUE(dm::test::relClose(lb.hammer.cushion.stiffness_Npm, 9300.0 * dm::units::kip / dm::units::inch, 1e-12));
  EXPECT_FALSE(lb.hammer.pileCushion.has_value());
  // Same hammer as the explicit base model, so the same blow.
  EXPECT_TRUE(dm::RecordGenerator(lb).generate().record.force_N[0] == generate(baseModel()).record.force_N[0]);
  j["hammer"] = json::parse(R"({"preset": "delmag-d12", "ram_weight_kip": 2.75, "impact_velocity_mps": 4.0})");
  const dm::SynthModel d12 = dm::SynthModel::fromJson(j);
  EXPECT_TRUE(dm::test::relClose(d12.hammer.ramMass_kg * dm::units::g, 2.75 * dm::units::kip, 1e-12));
  EXPECT_TRUE(dm::test::relClose(d12.hammer.helmetMass_kg * dm::units::g, 1.20 * dm::units::kip, 1e-12));
  EXPECT_TRUE(dm::test::relClose(d12.hammer.cushion.stiffness_Npm, 2400.0 * dm::units::kip / dm::units::inch, 1e-12));
  j["hammer"] = json::parse(R"({"preset": "vulcan-06", "impact_velocity_mps": 4.0})");
  EXPECT_THROW((void)dm::SynthModel::fromJson(j), std::invalid_argument);
  j["hammer"] = json::parse(R"({"preset": "delmag-d12"})");
  EXPECT_THROW((void)dm::SynthModel::fromJson(j), std::invalid_argument);  // the velocity is never preset
}

TEST(Synth, ListShapeSpreadsTheShaftOverItsLayers) {
  json j = baseModel();
  j["soil"]["shaft"] = json::parse(R"({"ultimate_kN": 600.0, "shape": "list", "quake_mm": 2.5,
      "layers": [{"from_m": 0.0, "to_m": 5.0, "weight": 0.0}, {"from_m": 5.0, "to_m": 30.0, "weight": 2.0}]})");
  const auto r = generate(j);
  double above5 = 0.0, total = 0.0;
  for (const auto& e : r.truth.soil) {
    if (e.toe) continue;
    total += e.ultimate_N;
    if (e.depth_m <= 5.0 + 1e-9) above5 += e.ultimate_N;
  }
  EXPECT_TRUE(dm::test::relClose(total, 600.0e3, 1e-12));
  EXPECT_LT(above5, 1e-9 * total + 1.0);
}

TEST(SynthData, TruthFilesAreConsistentAndCoverTheCases) {
  int us = 0;
  for (const std::string& name : dm::test::bundledRecords()) {
    const json t = json::parse(readAll(dm::test::sourcePath(std::string("data/") + name + ".truth.json")));
    double shaft = 0.0, toe = 0.0;
    for (const auto& e : t["soil"]["segments"]) (e["kind"] == "toe" ? toe : shaft) += e["ultimate_N"].get<double>();
    const double total = t["soil"]["total_ultimate_N"].get<double>();
    EXPECT_TRUE(dm::test::relClose(shaft, t["soil"]["shaft_ultimate_N"].get<double>(), 1e-9)) << name;
    EXPECT_TRUE(dm::test::relClose(toe, t["soil"]["toe_ultimate_N"].get<double>(), 1e-9)) << name;
    EXPECT_TRUE(dm::test::relClose(shaft + toe, total, 1e-9)) << name;
    EXPECT_DOUBLE_EQ(t["capacity_N"].get<double>(), total) << name;
    EXPECT_DOUBLE_EQ(t["dynamic_shear_N"].get<double>(), total - t["precompression_N"].get<double>()) << name;
    EXPECT_EQ(t["effects"], json::array()) << name;
    EXPECT_EQ(t["generator"], dm::RecordGenerator::kGenerator) << name;
    if (t["units"] == "us") ++us;
    const dm::Record rec = dm::RecordReader().readFile(dm::test::sourcePath(std::string("data/") + name + ".csv"));
    EXPECT_EQ(rec.force_N.size(), 2u);
    EXPECT_EQ(rec.motion.size(), 2u);
    EXPECT_NEAR(rec.samplingRate(), 20000.0, 1e-6);
    EXPECT_NEAR(rec.pile.impedanceAtTop(), t["pile"]["impedance_Nspm"].get<double>(), 1e-6 * rec.pile.impedanceAtTop());
    // Conditioning finds the truth's impact and precompression in the noisy record.
    const dm::BlowSignals b = dm::condition(rec);
    EXPECT_NEAR(b.impactTime_s, t["impact_time_s"].get<double>(), 0.1e-3) << name;
    EXPECT_NEAR(b.precompression_N, t["precompression_N"].get<double>(), 0.01 * b.force.maxCoeff()) << name;
  }
  EXPECT_GE(us, 2);
}

TEST(SynthData, UsFileIsTheSameBlowAsTheSiFile) {
  const dm::Record si = dm::RecordReader().readFile(dm::test::sourcePath("data/f60_mixed.csv"));
  const dm::Record us = dm::RecordReader().readFile(dm::test::sourcePath("data/f60_mixed_us.csv"));
  EXPECT_EQ(us.sourceUnits, dm::units::System::US);
  const dm::BlowSignals a = dm::condition(si);
  const dm::BlowSignals b = dm::condition(us);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NEAR(a.impactTime_s, b.impactTime_s, 1e-9);
  EXPECT_TRUE(dm::test::relClose(a.precompression_N, b.precompression_N, 1e-9));
  EXPECT_TRUE(dm::test::relClose(a.impedance_Nspm, b.impedance_Nspm, 1e-9));
  EXPECT_LT((a.force - b.force).cwiseAbs().maxCoeff(), 1e-9 * a.force.cwiseAbs().maxCoeff());
  EXPECT_LT((a.velocity - b.velocity).cwiseAbs().maxCoeff(), 1e-9 * a.velocity.cwiseAbs().maxCoeff());
}

TEST(SynthData, SlowRiseRecordHasASecondHigherVelocityMaximum) {
  const json t = json::parse(readAll(dm::test::sourcePath("data/toledo_slow_rise.truth.json")));
  const dm::SynthResult r = generate(t["model"]);
  const auto& s = r.signals;
  const int i0 = impactIndex(r);
  // Local maxima of the true velocity after impact, above 20 % of the overall maximum.
  const double vmax = s.velocity_mps.maxCoeff();
  std::vector<double> peaks;
  for (int i = i0 + 1; i + 1 < s.velocity_mps.size(); ++i)
    if (s.velocity_mps(i) > s.velocity_mps(i - 1) && s.velocity_mps(i) >= s.velocity_mps(i + 1) &&
        s.velocity_mps(i) > 0.2 * vmax)
      peaks.push_back(s.velocity_mps(i));
  ASSERT_GE(peaks.size(), 2u);
  EXPECT_GT(peaks[1], peaks[0] * 1.02);
}
