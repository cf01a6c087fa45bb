// RSA with an embedment: the matches that hold the residual state keep the soil on the elements the
// embedment gives soil to. Regression: the RSA stage built its parameterization without the embedment's first
// soil element, so the top element's soil (skin friction starting at the gauges, embedment >= L) was set to
// zero from the first RSA match on (the thesis's rule without an embedment, A3.6).

#include <gtest/gtest.h>

#include "DropHammerModel.h"

#include <nlohmann/json.hpp>

#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"

namespace dm {
namespace {

TEST(RsaEmbedment, TheTopElementKeepsItsSoilInTheRsaMatches) {
  // A short pile with skin friction from the gauges down (uniform shaft over the whole length).
  const nlohmann::json model =
      test::dropHammerModel("RSA embedment", 1802, test::concretePile12m(), 60, {600.0, 600.0, 2.5}, 5000.0, 0.6);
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
