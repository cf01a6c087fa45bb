// Splices with slack (PileSplice) in the generator's model JSON and in the records the generator makes, against
// the wave-mechanics hand calculation (as PileSpliceTest does for the solvers, here on a generated blow).
//
// A lightly resisted uniform pile (L, c, Z) with a splice of slack s at depth x_s. The hammer sends down the
// gauges a wave W_d(t) = (F + Z v) / 2, whose displacement there is u_d(t) = integral of W_d / Z. While the slack
// is open the upper face is a free end: it moves with 2 u_d(t - x_s/c), the lower part is at rest, and the
// joint closes when 2 u_d = s, i.e. at t_s + x_s/c, where t_s is the time at which u_d reaches s/2 at the gauges.
//   - The open joint reflects the incident wave as a free end: at the gauges the upward wave
//     W_u = (F - Z v) / 2 is -W_d(t - 2 x_s/c) from 2 x_s/c after the front until t_s + 2 x_s/c, then (equal
//     impedances, rigid contact) it is back to zero: a step up of W_d(t_s).
//   - The wave front below the splice starts at the closure and reaches the toe at t_s + L/c. Without the
//     splice the toe (a free end at first: twice the incident displacement) reaches a small displacement
//     u_thr at t(u_d = u_thr / 2) + L/c, so the splice delays the toe by tau_c = t_s - t(u_d = u_thr / 2).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "synth/RecordGenerator.h"

namespace {

using nlohmann::json;

constexpr double kSpliceRecDepth_m = 8.0;
constexpr double kSpliceRecSlack_m = 2e-3;
constexpr double kSpliceRecLength_m = 20.0;
constexpr double kSpliceRecToeUltimate_N = 50e3, kSpliceRecToeQuake_m = 2.5e-3;

// A 20 m precast concrete pile under a 5 t drop hammer, nearly free (1 kN of shaft, a 50 kN toe), with a
// splice of 2 mm slack at 8 m; \p pileModel "lumped" or "characteristics", \p spliced false: the same pile
// without it.
json spliceRecordModel(const std::string& pileModel, bool spliced) {
  json j = json::parse(R"({
    "name": "spliced concrete", "blow": "S-1", "seed": 1818, "units": "si",
    "pile": {"segments": [{"length_m": 20.0, "area_m2": 0.1225, "modulus_GPa": 35.0, "density_kgpm3": 2450.0}],
             "elements": 200},
    "hammer": {"ram_mass_kg": 5000.0, "drop_height_m": 0.5, "cushion": {"stiffness_Npm": 1.2e9, "restitution": 0.8},
               "helmet_mass_kg": 600.0, "pile_cushion": {"stiffness_Npm": 4.0e9, "restitution": 0.5}},
    "soil": {"shaft": {"ultimate_kN": 1.0, "shape": "uniform", "quake_mm": 2.5, "damping_Z": 0.0},
             "toe": {"ultimate_kN": 50.0, "quake_mm": 2.5, "damping_Z": 0.0}},
    "record": {"sampling_Hz": 20000, "pre_impact_ms": 5.0, "duration_Lc": 6.0},
    "effects": []
  })");
  j["pile_model"] = pileModel;
  if (spliced) j["pile"]["splices"] = json::array({{{"depth_m", kSpliceRecDepth_m}, {"slack_mm", 2.0}}});
  return j;
}

std::string spliceModelError(const json& j) {
  try {
    (void)dm::SynthModel::fromJson(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

// First time (interpolated between samples) after \p after at which \p y crosses \p level, upwards if \p rising.
double spliceCrossing(const Eigen::VectorXd& t, const Eigen::VectorXd& y, double level, bool rising, double after) {
  for (Eigen::Index j = 1; j < t.size(); ++j) {
    if (t(j) <= after) continue;
    const double a = y(j - 1) - level, b = y(j) - level;
    if (rising ? (a < 0.0 && b >= 0.0) : (a > 0.0 && b <= 0.0)) return t(j - 1) + (t(j) - t(j - 1)) * a / (a - b);
  }
  return -1.0;
}

TEST(PileSpliceJson, ModelRoundTripsTheSplicesAndTheTruthEchoesThem) {
  json j = spliceRecordModel("lumped", true);
  j["pile"]["splices"].push_back({{"depth_ft", 50.0}, {"slack_in", 0.1}, {"tension_limit_kip", 20.0}});
  const dm::SynthModel m = dm::SynthModel::fromJson(j);
  ASSERT_EQ(m.pile.splices().size(), 2U);
  EXPECT_EQ(m.pile.splices()[0].depth_m, 8.0);
  EXPECT_NEAR(m.pile.splices()[0].slack_m, 2e-3, 1e-15);
  EXPECT_EQ(m.pile.splices()[0].tensionLimit_N, 0.0);  // absent: no tension through the joint
  EXPECT_NEAR(m.pile.splices()[1].depth_m, 15.24, 1e-12);
  EXPECT_NEAR(m.pile.splices()[1].slack_m, 2.54e-3, 1e-15);
  EXPECT_NEAR(m.pile.splices()[1].tensionLimit_N, 20.0 * 4448.2216152605, 1e-6);
  const json out = m.toJson();
  ASSERT_TRUE(out["pile"].contains("splices")) << out["pile"].dump();
  EXPECT_EQ(out["pile"]["splices"][0],
            json({{"depth_m", 8.0}, {"slack_m", m.pile.splices()[0].slack_m}, {"tension_limit_N", 0.0}}));
  const dm::SynthModel back = dm::SynthModel::fromJson(out);
  ASSERT_EQ(back.pile.splices().size(), 2U);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.pile.splices()[k].depth_m, m.pile.splices()[k].depth_m);
    EXPECT_EQ(back.pile.splices()[k].slack_m, m.pile.splices()[k].slack_m);
    EXPECT_EQ(back.pile.splices()[k].tensionLimit_N, m.pile.splices()[k].tensionLimit_N);
  }
  EXPECT_EQ(back.toJson(), out);
  // A model without splices keeps its canonical JSON (no "splices" key), and so does its truth.
  EXPECT_FALSE(dm::SynthModel::fromJson(spliceRecordModel("lumped", false)).toJson()["pile"].contains("splices"));
  const dm::SynthResult gen =
      dm::RecordGenerator(dm::SynthModel::fromJson(spliceRecordModel("lumped", true))).generate();
  const json truth = gen.truth.toJson();
  ASSERT_TRUE(truth["pile"].contains("splices")) << truth["pile"].dump();
  EXPECT_EQ(truth["pile"]["splices"][0]["depth_m"], 8.0);
  EXPECT_NEAR(truth["pile"]["splices"][0]["slack_m"].get<double>(), 2e-3, 1e-15);
}

TEST(PileSpliceJson, BadValuesNameTheKeyPath) {
  json j = spliceRecordModel("lumped", true);
  j["pile"]["splices"][0]["slack_mm"] = -1.0;
  EXPECT_NE(spliceModelError(j).find("pile.splices[0].slack_mm: must be >= 0"), std::string::npos)
      << spliceModelError(j);
  j = spliceRecordModel("lumped", true);
  j["pile"]["splices"][0]["depth_m"] = 25.0;
  EXPECT_NE(spliceModelError(j).find("pile.splices[0].depth_m: must lie inside the pile"), std::string::npos)
      << spliceModelError(j);
  j = spliceRecordModel("lumped", true);
  j["pile"]["splices"][0]["tension_limit_kN"] = -5.0;
  EXPECT_NE(spliceModelError(j).find("pile.splices[0].tension_limit_kN: must be >= 0"), std::string::npos)
      << spliceModelError(j);
  j = spliceRecordModel("lumped", true);
  j["pile"]["splices"][0]["slack_m"] = 0.002;  // and slack_mm
  EXPECT_NE(spliceModelError(j).find("pile.splices[0]: give only one of"), std::string::npos) << spliceModelError(j);
  j = spliceRecordModel("lumped", true);
  j["pile"]["splices"][0]["gap_mm"] = 1.0;
  EXPECT_NE(spliceModelError(j).find("pile.splices[0]: unknown key \"gap_mm\""), std::string::npos)
      << spliceModelError(j);
  j = spliceRecordModel("lumped", true);
  j["pile"]["splices"][0].erase("slack_mm");
  EXPECT_NE(spliceModelError(j).find("pile.splices[0]: missing slack"), std::string::npos) << spliceModelError(j);
  j = spliceRecordModel("lumped", true);
  j["pile"]["splices"] = 3;
  EXPECT_NE(spliceModelError(j).find("pile.splices: expected an array"), std::string::npos) << spliceModelError(j);
  // A blow sequence's rest state is linear: a spliced pile is refused rather than its joint ignored.
  EXPECT_THROW(
      (void)dm::RecordGenerator(dm::SynthModel::fromJson(spliceRecordModel("lumped", true))).generateSequence(2),
      std::invalid_argument);
}

// Both generator pile models carry the splice: the open joint's free-end reflection ends, and the toe starts,
// when the hand calculation says, and the toe is late by tau_c against the same pile without the splice.
TEST(PileSpliceGenerator, TwoMillimetreSlackShowsInTheRecordAsTheHandCalculation) {
  for (const std::string pileModel : {"characteristics", "lumped"}) {
    const dm::SynthResult spliced =
        dm::RecordGenerator(dm::SynthModel::fromJson(spliceRecordModel(pileModel, true))).generate();
    const dm::SynthResult plain =
        dm::RecordGenerator(dm::SynthModel::fromJson(spliceRecordModel(pileModel, false))).generate();
    const dm::PileModel& pile = plain.truth.pile;
    const double z = pile.impedanceAtTop(), c = pile.waveSpeedAtTop();
    ASSERT_EQ(spliced.truth.pile.splices().size(), 1U);
    const dm::SynthHistory& sig = spliced.signals;
    const Eigen::VectorXd& t = sig.time_s;
    const Eigen::Index count = t.size();
    const double ts = t(1) - t(0);
    // The downward and upward waves at the gauges, and the downward wave's displacement there.
    Eigen::VectorXd down(count), upward(count), downDisp(count);
    for (Eigen::Index j = 0; j < count; ++j) {
      down(j) = 0.5 * (sig.force_N(j) + z * sig.velocity_mps(j));
      upward(j) = 0.5 * (sig.force_N(j) - z * sig.velocity_mps(j));
      downDisp(j) = j == 0 ? 0.0 : downDisp(j - 1) + 0.5 * ts * (down(j - 1) + down(j)) / z;
    }
    const double impact = spliced.truth.impactTime_s, peak = down.maxCoeff();
    // The front: the downward wave at 1 % of its peak; the open joint's reflection starts 2 x_s/c later.
    const double front = spliceCrossing(t, down, 0.01 * peak, true, impact - ts);
    const double tSlack = spliceCrossing(t, downDisp, 0.5 * kSpliceRecSlack_m, true, impact - ts);
    ASSERT_GT(front, 0.0);
    ASSERT_GT(tSlack, front);
    ASSERT_LT(tSlack - front, 2.0 * kSpliceRecDepth_m / c) << "the closure must precede the reflection's return";
    const double step = down(static_cast<Eigen::Index>(std::lround(tSlack / ts)));  // W_d(t_s)
    const double reflStartPredicted = front + 2.0 * kSpliceRecDepth_m / c;
    const double reflStart = spliceCrossing(t, upward, -0.01 * peak, false, impact);
    const double reflEndPredicted = tSlack + 2.0 * kSpliceRecDepth_m / c;
    const double reflEnd = spliceCrossing(t, upward, -0.5 * step, true, reflStartPredicted + 0.5 * (tSlack - front));
    // The toe: its static resistance reaches 0.2 % of the toe ultimate at the toe displacement u_thr.
    const double level = 2e-3 * kSpliceRecToeUltimate_N;
    const double uThr = level / (kSpliceRecToeUltimate_N / kSpliceRecToeQuake_m);
    const double toeSplicedPredicted = tSlack + kSpliceRecLength_m / c;
    const double toeSpliced = spliceCrossing(t, sig.toeStatic_N.cwiseAbs(), level, true, impact);
    const double toePlainPredicted =
        spliceCrossing(t, downDisp, 0.5 * uThr, true, impact - ts) + kSpliceRecLength_m / c;
    const double toePlain = spliceCrossing(t, plain.signals.toeStatic_N.cwiseAbs(), level, true, impact);
    const double tauC = toeSplicedPredicted - toePlainPredicted;
    std::printf(
        "%s generator (samples %.0f us): slack 2 mm at 8 m closes %.3f ms after the front (tau_c %.3f ms, "
        "step %.0f kN)\n  open joint's reflection starts %.4f ms (predicted %.4f), ends %.4f ms (predicted %.4f)\n"
        "  toe starts %.4f ms (predicted %.4f); without the splice %.4f ms (predicted %.4f): delay %.4f ms "
        "(predicted %.4f)\n",
        pileModel.c_str(), ts * 1e6, (tSlack - front) * 1e3, tauC * 1e3, step / 1e3, (reflStart - impact) * 1e3,
        (reflStartPredicted - impact) * 1e3, (reflEnd - impact) * 1e3, (reflEndPredicted - impact) * 1e3,
        (toeSpliced - impact) * 1e3, (toeSplicedPredicted - impact) * 1e3, (toePlain - impact) * 1e3,
        (toePlainPredicted - impact) * 1e3, (toeSpliced - toePlain) * 1e3, tauC * 1e3);
    // Two samples (100 us at 20 kHz); three for the lumped chain, whose step front (the closure's) runs ahead
    // of c by its dispersion precursor, about n^(1/3) element transit times over the n = 120 elements from
    // the splice to the toe (5 x 26 us), which the toe's small threshold catches.
    const double tol = (pileModel == "lumped" ? 3.0 : 2.0) * ts;
    EXPECT_NEAR(reflStart, reflStartPredicted, tol) << pileModel;
    EXPECT_NEAR(reflEnd, reflEndPredicted, tol) << pileModel;
    EXPECT_NEAR(toeSpliced, toeSplicedPredicted, tol) << pileModel;
    EXPECT_NEAR(toePlain, toePlainPredicted, tol) << pileModel;
    EXPECT_NEAR(toeSpliced - toePlain, tauC, tol) << pileModel;
    // Without the splice nothing comes back from x_s: the upward wave stays small until the toe's reflection.
    Eigen::VectorXd plainUp(count);
    for (Eigen::Index j = 0; j < count; ++j)
      plainUp(j) = 0.5 * (plain.signals.force_N(j) - z * plain.signals.velocity_mps(j));
    double early = 0.0;
    for (Eigen::Index j = 0; j < count && t(j) < front + 2.0 * kSpliceRecLength_m / c - 2.0 * ts; ++j)
      early = std::max(early, std::fabs(plainUp(j)));
    EXPECT_LT(early, 0.02 * peak) << pileModel;
  }
}

}  // namespace
