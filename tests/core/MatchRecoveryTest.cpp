// Recovery of the generator's truth by the matchers (issue: automated signal matching). The records come
// from the continuous-pile generator (core/synth, >= 300 elements, explicit integration, hammer and
// cushions), not from the matcher's own lumped model. Cases: every bundled data/ record plus ten seeded
// generator models defined below (toe, friction, mixed, high damping, short and long piles).
//
// Compared quantities (SI):
// - total shear S_o against the truth's dynamic shear (capacity - S_p): R_o = S_o + S_p (App. A3.7);
// - toe: the matched toe plus its share of S_p (elastic distribution, see BlowMatcher) against the truth
//   toe, as a fraction of the truth capacity;
// - the reported capacity range against the truth capacity.

#include <gtest/gtest.h>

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
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"

namespace {

struct Case {
  std::string name;
  dm::Record record;
  double capacity = 0.0, dynamicShear = 0.0, toe = 0.0;
};

struct Row {
  std::string name;
  double shearErr = 0.0;  // relative
  double toeErr = 0.0;    // fraction of the truth capacity
  bool inRange = false;
};

nlohmann::json model(const std::string& name, int seed, nlohmann::json pile, nlohmann::json hammer, nlohmann::json soil,
                     double precompression_kN) {
  return {{"name", name},
          {"blow", "R-" + std::to_string(seed)},
          {"seed", seed},
          {"units", "si"},
          {"pile", pile},
          {"hammer", hammer},
          {"precompression", {{"force_kN", precompression_kN}, {"ramp_Lc", 10.0}}},
          {"soil", soil},
          {"record", {{"sampling_Hz", 20000}, {"pre_impact_ms", 5.0}, {"duration_Lc", 10.0}}},
          {"effects", nlohmann::json::array()}};
}

nlohmann::json pipe(double L, double areaCm2) {
  return {{"segments", {{{"length_m", L}, {"area_cm2", areaCm2}, {"modulus_GPa", 210.0}, {"density_kgpm3", 7850.0}}}},
          {"elements", 300}};
}
nlohmann::json concrete(double L, double area) {
  return {{"segments", {{{"length_m", L}, {"area_m2", area}, {"modulus_GPa", 35.0}, {"density_kgpm3", 2450.0}}}},
          {"elements", 300}};
}
nlohmann::json dropHammer(double mass, double height) {
  return {{"name", "drop hammer"},
          {"ram_mass_kg", mass},
          {"drop_height_m", height},
          {"cushion", {{"stiffness_Npm", 1.5e9}, {"restitution", 0.8}}},
          {"helmet_mass_kg", 800.0}};
}
nlohmann::json soil(double shaft, const std::string& shape, double toe, double skinZ, double toeZ, double qs = 2.5,
                    double qt = 2.5) {
  return {{"shaft", {{"ultimate_kN", shaft}, {"shape", shape}, {"quake_mm", qs}, {"damping_Z", skinZ}}},
          {"toe", {{"ultimate_kN", toe}, {"quake_mm", qt}, {"damping_Z", toeZ}}}};
}

std::vector<Case> generatedCases() {
  std::vector<nlohmann::json> models = {
      model("pipe 25 m toe bearing", 3101, pipe(25, 120), dropHammer(4000, 0.8), soil(300, "uniform", 1200, 0.1, 0.3),
            40),
      model("pipe 15 m friction", 3102, pipe(15, 100), dropHammer(3000, 0.6), soil(700, "triangular", 100, 0.2, 0.1),
            30),
      model("H-pile 20 m mixed", 3103, pipe(20, 140), dropHammer(4000, 0.7), soil(500, "uniform", 500, 0.15, 0.25), 50),
      model("concrete 12 m high damping", 3104, concrete(12, 0.09), dropHammer(4000, 0.6),
            soil(500, "uniform", 300, 0.6, 0.4), 0),
      model("pipe 8 m short mixed", 3105, pipe(8, 100), dropHammer(2500, 0.6), soil(200, "uniform", 600, 0.1, 0.3), 30),
      model("pipe 40 m long friction", 3106, pipe(40, 160), dropHammer(6000, 0.8),
            soil(1400, "triangular", 200, 0.2, 0.2), 60),
      model("concrete 25 m mixed", 3107, concrete(25, 0.16), dropHammer(7000, 0.6),
            soil(900, "triangular", 900, 0.2, 0.3), 0),
      model("pipe 18 m damped skin", 3108, pipe(18, 100), dropHammer(4000, 0.7), soil(400, "uniform", 700, 0.45, 0.2),
            40),
      model("H-pile 35 m friction", 3109, pipe(35, 150), dropHammer(6000, 0.8), soil(1300, "uniform", 300, 0.2, 0.15),
            80),
      model("pipe 12 m toe, stiff quake", 3110, pipe(12, 110), dropHammer(3500, 0.7),
            soil(150, "uniform", 1000, 0.1, 0.35, 2.0, 1.5), 50),
  };
  std::vector<Case> cases;
  for (const auto& m : models) {
    const dm::SynthResult r = dm::RecordGenerator(dm::SynthModel::fromJson(m)).generate();
    cases.push_back({m["name"].get<std::string>(), r.record, r.truth.capacity_N(), r.truth.dynamicShear_N(),
                     r.truth.toeUltimate_N});
  }
  return cases;
}

std::vector<Case> bundledCases() {
  std::vector<Case> cases;
  for (const auto& entry : std::filesystem::directory_iterator(dm::test::sourcePath("data"))) {
    const std::filesystem::path p = entry.path();
    if (p.extension() != ".csv") continue;
    const std::string stem = p.stem().string();
    // A US-units twin of an SI record is the same blow: count it once.
    if (stem.size() > 3 && stem.compare(stem.size() - 3, 3, "_us") == 0 &&
        std::filesystem::exists(p.parent_path() / (stem.substr(0, stem.size() - 3) + ".csv")))
      continue;
    std::filesystem::path truthPath = p;
    truthPath.replace_extension(".truth.json");
    if (!std::filesystem::exists(truthPath)) continue;
    const nlohmann::json t = nlohmann::json::parse(std::ifstream(truthPath));
    if (!t["effects"].empty()) continue;  // hidden-effect records belong to the diagnosis tests
    cases.push_back({p.stem().string(), dm::RecordReader().readFile(p.string()), t["capacity_N"].get<double>(),
                     t["dynamic_shear_N"].get<double>(), t["soil"]["toe_ultimate_N"].get<double>()});
  }
  return cases;
}

Row evaluate(const Case& c, dm::MatchMethod method) {
  const dm::BlowSignals blow = dm::condition(c.record);
  dm::MatchRequest req;
  req.method = method;
  req.elements = 10;
  const dm::MatchReport rep = dm::matchBlow(blow, req);
  const dm::Solution& s = rep.solution;
  Row row;
  row.name = c.name;
  row.shearErr = s.shearTotal() / c.dynamicShear - 1.0;
  row.toeErr = (s.toeCapacity() - c.toe) / c.capacity;
  row.inRange = c.capacity >= s.capacityRange_N[0] && c.capacity <= s.capacityRange_N[1];
  return row;
}

const std::vector<Case>& MatchRecoveryCases();

class MatchRecovery : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_cases = bundledCases();
    const auto more = generatedCases();
    s_cases.insert(s_cases.end(), more.begin(), more.end());
  }
  static std::vector<Case> s_cases;

 public:
  static const std::vector<Case>& cases() { return s_cases; }
};
std::vector<Case> MatchRecovery::s_cases;
const std::vector<Case>& MatchRecoveryCases() { return MatchRecovery::cases(); }

struct Tally {
  int shearOk = 0, toeOk = 0, rangeOk = 0, n = 0;
};

Tally autoTable() {
  static Tally tally;
  static bool done = false;
  if (done) return tally;
  std::printf("\nmethod auto, N = 10\n%-34s %9s %9s %6s\n", "case", "shear", "toe/R", "range");
  for (const Case& c : MatchRecoveryCases()) {
    const Row r = evaluate(c, dm::MatchMethod::Auto);
    tally.shearOk += std::fabs(r.shearErr) <= 0.07;
    tally.toeOk += std::fabs(r.toeErr) <= 0.12;
    tally.rangeOk += r.inRange;
    ++tally.n;
    std::printf("%-34s %+8.1f%% %+8.1f%% %6s\n", r.name.c_str(), 100 * r.shearErr, 100 * r.toeErr,
                r.inRange ? "in" : "OUT");
  }
  std::printf("shear within 7%%: %d/%d, toe within 12%% of R: %d/%d, truth in range: %d/%d\n", tally.shearOk, tally.n,
              tally.toeOk, tally.n, tally.rangeOk, tally.n);
  done = true;
  return tally;
}

TEST_F(MatchRecovery, AutoRecoversShearToeAndRange) {
  ASSERT_GE(s_cases.size(), 15u) << "need the bundled records plus ten generated cases";
  const Tally t = autoTable();
  EXPECT_GE(t.shearOk, 0.9 * t.n);
  EXPECT_GE(t.toeOk, 0.9 * t.n);
  EXPECT_GE(t.rangeOk, 0.8 * t.n);
}

// Method thesis: total shear within 15% on >= 80% of the cases. The worst cases are the heavily
// skin-damped concrete piles, where the thesis routine over-predicts shear, as the thesis itself reports
// for cohesive soils (Ch. IV.2).
TEST_F(MatchRecovery, ThesisRoutineRecoversShear) {
  int ok = 0;
  std::printf("\nmethod thesis, N = 10\n%-34s %9s %9s\n", "case", "shear", "toe/R");
  for (const Case& c : s_cases) {
    const Row r = evaluate(c, dm::MatchMethod::Thesis);
    ok += std::fabs(r.shearErr) <= 0.15;
    std::printf("%-34s %+8.1f%% %+8.1f%%\n", r.name.c_str(), 100 * r.shearErr, 100 * r.toeErr);
  }
  std::printf("shear within 15%%: %d/%zu\n", ok, s_cases.size());
  EXPECT_GE(ok, 0.8 * static_cast<double>(s_cases.size()));
}

}  // namespace
