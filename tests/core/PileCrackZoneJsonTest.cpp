// Crack zones (PileCrackZone) in the generator's model JSON, the site file's pile JSON, the record generator and
// the forward model's choice of pile model.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "match/ForwardModel.h"
#include "record/Conditioning.h"
#include "rsa/ResidualAnalysis.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"
#include "synth/RecordGenerator.h"

namespace {

using nlohmann::json;

// The bundled precast concrete pile (data/models/concrete20_cohesive.json), 20 m, with a crack zone.
json crackedModel(double ratio = 0.3) {
  json j = json::parse(R"({
    "name": "cracked concrete", "blow": "C-1", "seed": 2001, "units": "si",
    "pile": {"segments": [{"length_m": 20.0, "area_m2": 0.1225, "modulus_GPa": 35.0, "density_kgpm3": 2450.0}],
             "elements": 200},
    "hammer": {"ram_mass_kg": 5000.0, "drop_height_m": 0.5, "cushion": {"stiffness_Npm": 1.2e9, "restitution": 0.8},
               "helmet_mass_kg": 600.0, "pile_cushion": {"stiffness_Npm": 4.0e9, "restitution": 0.5}},
    "soil": {"shaft": {"ultimate_kN": 150.0, "shape": "uniform", "quake_mm": 3.0, "damping_Z": 0.1},
             "toe": {"ultimate_kN": 50.0, "quake_mm": 4.0, "damping_Z": 0.1}},
    "record": {"sampling_Hz": 20000, "pre_impact_ms": 5.0, "duration_Lc": 8.0},
    "effects": []
  })");
  j["pile"]["cracked"] = json::array({{{"top_m", 6.0}, {"bottom_m", 12.0}, {"tension_ratio", ratio}}});
  return j;
}

std::string errorOf(const json& j) {
  try {
    (void)dm::SynthModel::fromJson(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PileCrackZoneJson, ModelRoundTripsTheZones) {
  json j = crackedModel();
  j["pile"]["cracked"].push_back({{"top_ft", 50.0}, {"bottom_m", 19.0}, {"tension_ratio", 0.5}});  // 15.24 m
  const dm::SynthModel m = dm::SynthModel::fromJson(j);
  ASSERT_EQ(m.pile.crackZones().size(), 2U);
  EXPECT_EQ(m.pile.crackZones()[0].top_m, 6.0);
  EXPECT_EQ(m.pile.crackZones()[0].bottom_m, 12.0);
  EXPECT_EQ(m.pile.crackZones()[0].tensionRatio, 0.3);
  EXPECT_NEAR(m.pile.crackZones()[1].top_m, 15.24, 1e-12);
  const json out = m.toJson();
  ASSERT_TRUE(out["pile"].contains("cracked"));
  const dm::SynthModel back = dm::SynthModel::fromJson(out);
  ASSERT_EQ(back.pile.crackZones().size(), 2U);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.pile.crackZones()[k].top_m, m.pile.crackZones()[k].top_m);
    EXPECT_EQ(back.pile.crackZones()[k].bottom_m, m.pile.crackZones()[k].bottom_m);
    EXPECT_EQ(back.pile.crackZones()[k].tensionRatio, m.pile.crackZones()[k].tensionRatio);
  }
  EXPECT_EQ(back.toJson(), out);
  // A model without zones keeps its canonical JSON (no "cracked" key).
  json plain = crackedModel();
  plain["pile"].erase("cracked");
  EXPECT_FALSE(dm::SynthModel::fromJson(plain).toJson()["pile"].contains("cracked"));
}

TEST(PileCrackZoneJson, BadValuesNameTheKeyPath) {
  for (const double r : {0.0, 1.5, -0.2}) {
    const std::string e = errorOf(crackedModel(r));
    EXPECT_NE(e.find("pile.cracked[0].tension_ratio"), std::string::npos) << e;
  }
  json j = crackedModel();
  j["pile"]["cracked"][0]["bottom_m"] = 25.0;
  EXPECT_NE(errorOf(j).find("pile.cracked[0]"), std::string::npos) << errorOf(j);
  j = crackedModel();
  j["pile"]["cracked"][0]["ratio"] = 0.5;
  EXPECT_NE(errorOf(j).find("pile.cracked[0]: unknown key \"ratio\""), std::string::npos) << errorOf(j);
  j = crackedModel();
  j["pile"]["cracked"][0].erase("tension_ratio");
  EXPECT_NE(errorOf(j).find("pile.cracked[0]: missing \"tension_ratio\""), std::string::npos) << errorOf(j);
  j = crackedModel();
  j["pile"]["cracked"] = 3;
  EXPECT_NE(errorOf(j).find("pile.cracked: expected an array"), std::string::npos) << errorOf(j);
  j = crackedModel();
  j["pile"]["cracked"].push_back({{"top_m", 10.0}, {"bottom_m", 14.0}, {"tension_ratio", 0.5}});
  EXPECT_NE(errorOf(j).find("pile.cracked: crack zones overlap"), std::string::npos) << errorOf(j);
  // The characteristics generator refuses the zone rather than ignoring it.
  j = crackedModel();
  j["pile_model"] = "characteristics";
  EXPECT_NE(errorOf(j).find("pile.cracked: the characteristics pile model cannot"), std::string::npos) << errorOf(j);
}

// The lumped generator carries the zone: the record is the sound pile's until tension first reaches the zone
// (the blow's compression passes it at full modulus), then it differs.
TEST(PileCrackZoneGenerator, TheRecordChangesOnlyOnceTensionReachesTheZone) {
  json soundJson = crackedModel();
  soundJson["pile"].erase("cracked");
  const dm::SynthResult cracked = dm::RecordGenerator(dm::SynthModel::fromJson(crackedModel(0.1))).generate();
  const dm::SynthResult sound = dm::RecordGenerator(dm::SynthModel::fromJson(soundJson)).generate();
  ASSERT_EQ(cracked.signals.force_N.size(), sound.signals.force_N.size());
  const double lc = sound.truth.pile.travelTime();
  const double peak = sound.signals.force_N.cwiseAbs().maxCoeff();
  // No wave returns from the zone (6 m down) before 2 * 6 m / c = 0.6 L/c after impact: until then the records
  // agree to round-off (the compression front passes the zone at full modulus).
  double early = 0.0, late = 0.0;
  for (int j = 0; j < sound.signals.time_s.size(); ++j) {
    const double t = sound.signals.time_s(j) - sound.truth.impactTime_s;
    const double d = std::fabs(cracked.signals.force_N(j) - sound.signals.force_N(j));
    if (t < 2.0 * 6.0 / 20.0 * lc) early = std::max(early, d);
    late = std::max(late, d);
  }
  std::printf("gauge force, cracked (r = 0.1, 6-12 m) vs sound: %.3g of the peak before 0.6 L/c, %.3g after\n",
              early / peak, late / peak);
  EXPECT_LT(early, 1e-9 * peak);
  EXPECT_GT(late, 0.02 * peak);
  ASSERT_EQ(cracked.truth.pile.crackZones().size(), 1U);
  EXPECT_TRUE(cracked.truth.toJson()["pile"].contains("cracked"));
  EXPECT_THROW((void)dm::RecordGenerator(dm::SynthModel::fromJson(crackedModel())).generateSequence(2),
               std::invalid_argument);
}

// Matching a cracked pile: the forward model takes the lumped model whatever was asked, and says so.
TEST(PileCrackZoneGenerator, TheForwardModelSwitchesACrackedPileToTheLumpedModel) {
  const dm::SynthResult gen = dm::RecordGenerator(dm::SynthModel::fromJson(crackedModel())).generate();
  dm::BlowSignals blow = dm::condition(gen.record);
  ASSERT_EQ(blow.pile.crackZones().size(), 1U);  // the generated record's pile, in memory
  dm::ForwardModelParams p;
  p.pileModel = dm::PileModelKind::Characteristics;
  const dm::ForwardModel cracked(blow, p);
  EXPECT_EQ(cracked.pileModel(), dm::PileModelKind::Lumped);
  // RSA's rest state is linear: refused rather than found on the sound pile.
  dm::SoilParameters soil = dm::SoilParameters::zeros(cracked.elements());
  soil.quake_m.setConstant(2.5e-3);
  soil.ultimate_N.setConstant(1e4);
  EXPECT_THROW((void)dm::residualState(cracked, soil, {}, {}), std::invalid_argument);
  // And the matcher with its default (characteristics) request: a match on the lumped model, reported so.
  dm::MatchRequest request;
  const dm::MatchReport report = dm::matchBlow(blow, request);
  std::printf("match of the cracked pile's record: pile model %s, MQ %.4f, capacity %.0f kN (truth %.0f kN)\n",
              dm::toString(report.solution.pileModel), report.solution.quality.quality,
              report.solution.capacity() / 1e3, gen.truth.capacity_N() / 1e3);
  EXPECT_EQ(report.solution.pileModel, dm::PileModelKind::Lumped);
  blow.pile.setCrackZones({});
  const dm::ForwardModel sound(blow, p);
  EXPECT_EQ(sound.pileModel(), dm::PileModelKind::Characteristics);
}

TEST(PileCrackZoneJson, SiteFilePileRoundTripsAndNamesBadValues) {
  const std::filesystem::path dir = dm::test::tempRoot() / "site_cracked";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "test.dmsite").string();
  std::int64_t id = 0;
  {
    dm::SiteDatabase db = dm::SiteDatabase::create(path, {"s", dm::units::System::SI, ""});
    dm::SitePile p;
    p.name = "P-1";
    p.pile = dm::PileModel::uniform(20.0, 0.1225, 35e9, 2450.0);
    p.pile.setCrackZones({{6.0, 12.0, 0.3}});
    id = db.addPile(p);
  }
  {
    dm::SiteDatabase db = dm::SiteDatabase::open(path);
    const dm::SitePile p = db.pile(id);
    ASSERT_EQ(p.pile.crackZones().size(), 1U);
    EXPECT_EQ(p.pile.crackZones()[0].top_m, 6.0);
    EXPECT_EQ(p.pile.crackZones()[0].bottom_m, 12.0);
    EXPECT_EQ(p.pile.crackZones()[0].tensionRatio, 0.3);
    db.connection().exec("UPDATE piles SET pile_json = replace(pile_json, '0.3', '1.5')");
  }
  dm::SiteDatabase db = dm::SiteDatabase::open(path);
  try {
    (void)db.pile(id);
    ADD_FAILURE() << "no error";
  } catch (const dm::SiteError& e) {
    EXPECT_NE(std::string(e.what()).find("cracked[0].tension_ratio"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
