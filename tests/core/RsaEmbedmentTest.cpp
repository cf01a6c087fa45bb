// RSA with an embedment: the matches that hold the residual state keep the soil on the elements the
// embedment gives soil to. Regression: the RSA stage built its parameterization without the embedment's first
// soil element, so the top element's soil (skin friction starting at the gauges, embedment >= L) was set to
// zero from the first RSA match on (the thesis's rule without an embedment, A3.6).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"

namespace dm {
namespace {

TEST(RsaEmbedment, TheTopElementKeepsItsSoilInTheRsaMatches) {
  // A short pile with skin friction from the gauges down (uniform shaft over the whole length).
  const nlohmann::json model = {
      {"name", "RSA embedment"},
      {"blow", "1"},
      {"seed", 1802},
      {"units", "si"},
      {"pile_model", "characteristics"},
      {"pile",
       {{"segments", {{{"length_m", 12.0}, {"area_m2", 0.1225}, {"modulus_GPa", 35.0}, {"density_kgpm3", 2450.0}}}},
        {"elements", 60}}},
      {"hammer",
       {{"name", "drop hammer"},
        {"ram_mass_kg", 5000.0},
        {"drop_height_m", 0.6},
        {"cushion", {{"stiffness_Npm", 1.5e9}, {"restitution", 0.8}}},
        {"helmet_mass_kg", 800.0}}},
      {"soil",
       {{"shaft", {{"ultimate_kN", 600.0}, {"shape", "uniform"}, {"quake_mm", 2.5}, {"damping_Z", 0.3}}},
        {"toe", {{"ultimate_kN", 600.0}, {"quake_mm", 2.5}, {"damping_Z", 0.3}}}}},
      {"record", {{"sampling_Hz", 20000}, {"pre_impact_ms", 5.0}, {"duration_Lc", 10.0}}},
      {"effects", nlohmann::json::array()}};
  const SynthResult blow = RecordGenerator(SynthModel::fromJson(model)).generate();
  MatchRequest req;
  req.rsa = true;
  req.rsaMatches = 1;
  req.embedment_m = 12.0;  // the soil starts at the gauges: the top element carries soil
  req.optimizer.restarts = 0;
  req.optimizer.maxIterations = 8;
  req.optimizer.computeRanges = false;
  const MatchReport rep = matchBlow(condition(blow.record), req);
  ASSERT_TRUE(rep.rsa.has_value());
  ASSERT_GE(rep.rsa->matches, 1) << rep.rsa->message;  // the solution is that of an RSA match
  // The truth holds 60 kN on the top element (a tenth of the uniform shaft); the RSA match must not zero it.
  EXPECT_GT(rep.solution.soil.ultimate_N(0), 0.25 * 60e3) << rep.rsa->message;
}

}  // namespace
}  // namespace dm
