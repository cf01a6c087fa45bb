// The soil plug (PilePlug, effect "plug") against the toe equation of a bar ending in a mass, in both pile
// models, and the doctor on a generator record with a plug.
//
// Closed form: a free uniform pile with a plug of mass m and dashpot c at the toe, loaded at the top by the
// force F(t) = Z v0 sin(pi t / Tp), t < Tp. The incident wave reaches the toe at L/c; until the reflection has
// gone to the top and back (3L/c) the toe obeys
//   m dv/dt + (Z + c) v = 2 F(t - L/c)
// (a free toe, m = c = 0, gives v = 2 v_i; a large m a rigid end). For a half-sine incident wave it has the
// solution, with theta = m / (Z + c), w = pi / Tp and tau = t - L/c < Tp,
//   v(tau) = 2 Z v0 / (Z + c) / (1 + (w theta)^2) [sin(w tau) - w theta cos(w tau) + w theta exp(-tau/theta)],
// and after the pulse (tau > Tp) the free decay v(Tp) exp(-(tau - Tp)/theta).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "diagnose/Diagnoser.h"
#include "pile/CharacteristicsMesh.h"
#include "pile/PileModel.h"
#include "record/Conditioning.h"
#include "soil/SoilModel.h"
#include "solver/CharacteristicsSolver.h"
#include "solver/LumpedMassSolver.h"
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"

namespace {

using dm::PileModel;
using dm::SolverResult;

constexpr double kL = 20.0, kArea = 0.01, kModulus = 2.1e11, kDensity = 7850.0;

double toeVelocity(double tau, double v0, double Tp, double Z, double m, double c) {
  if (tau <= 0.0) return 0.0;
  const double theta = m / (Z + c), w = std::numbers::pi / Tp, wt = w * theta;
  const auto during = [&](double s) {
    return 2.0 * Z * v0 / (Z + c) / (1.0 + wt * wt) *
           (std::sin(w * s) - wt * std::cos(w * s) + wt * std::exp(-s / theta));
  };
  return tau < Tp ? during(tau) : during(Tp) * std::exp(-(tau - Tp) / theta);
}

TEST(PilePlug, ToeOfBothModelsFollowsTheMassTerminatedBar) {
  PileModel pile = PileModel::uniform(kL, kArea, kModulus, kDensity);
  const double Z = pile.impedanceAtTop(), c = pile.waveSpeedAtTop();
  const double plugMass = 300.0, plugDamping = 0.5 * Z;  // theta = 0.49 ms
  pile.setPlug(dm::PilePlug{plugMass, plugDamping});
  const double v0 = 2.0, Tp = 2e-3;
  const double dtIn = 1e-6, tEnd = 3.0 * kL / c;
  const int m = static_cast<int>(tEnd / dtIn) + 1;
  Eigen::VectorXd t(m), f(m);
  for (int k = 0; k < m; ++k) {
    t(k) = k * dtIn;
    f(k) = t(k) < Tp ? Z * v0 * std::sin(std::numbers::pi * t(k) / Tp) : 0.0;
  }
  dm::SolverParams p;
  p.boundary = dm::TopBoundary::Force;
  const SolverResult lumped = dm::LumpedMassSolver(pile.discretize(401), p).run(t, f, dm::SoilModel(0));
  const SolverResult chars = dm::CharacteristicsSolver(dm::CharacteristicsMesh::build(pile, pile.travelTime() / 800), p)
                                 .run(t, f, dm::SoilModel(0));
  ASSERT_TRUE(lumped.ok() && chars.ok());
  // And the plug is what makes the difference: the free toe reaches 2 v0.
  const double peakFree = 2.0 * v0;
  for (const SolverResult* r : {&chars, &lumped}) {
    double sum = 0.0, peak = 0.0, peakModel = 0.0;
    int count = 0;
    for (int j = 0; j < r->steps(); ++j) {
      const double e = toeVelocity(r->t(j) - kL / c, v0, Tp, Z, plugMass, plugDamping);
      const double got = r->v(r->v.rows() - 1, j);
      sum += (got - e) * (got - e);
      peak = std::max(peak, std::fabs(e));
      peakModel = std::max(peakModel, got);
      ++count;
    }
    const double rms = std::sqrt(sum / count) / peak;
    std::printf("%s: toe velocity RMS %.5f of the peak %.3f m/s (free toe %.1f m/s); model peak %.3f\n",
                r == &chars ? "characteristics" : "lumped", rms, peak, peakFree, peakModel);
    EXPECT_LE(rms, r == &chars ? 0.005 : 0.02);
    EXPECT_LT(peak, 0.8 * peakFree);  // the closed form itself: the plug holds the toe back
  }
}

nlohmann::json plugModel(double mass_kg, double damping_Nspm) {
  nlohmann::json m = nlohmann::json::parse(std::ifstream(dm::test::sourcePath("data/doctor/models/gap_pipe15.json")));
  m["name"] = "Pipe 15 m, open-ended, soil plug";
  m["effects"] = nlohmann::json::array({{{"name", "plug"}, {"mass", mass_kg}, {"damping", damping_Nspm}}});
  return m;
}

// The generator's two pile models carry the same plug: their gauge forces agree with each other far better
// than either agrees with the record without the plug (an independent check of the characteristics
// generator's trapezoidal toe against the lumped chain's toe mass).
TEST(PilePlug, TheGeneratorsTwoPileModelsAgreeOnThePlug) {
  const auto force = [](nlohmann::json m, const char* model) {
    m["pile_model"] = model;
    return dm::RecordGenerator(dm::SynthModel::fromJson(m)).generate().signals.force_N;
  };
  const nlohmann::json plugged = plugModel(800.0, 1.0e5);
  nlohmann::json plain = plugged;
  plain["effects"] = nlohmann::json::array();
  const Eigen::VectorXd lumped = force(plugged, "lumped"), chars = force(plugged, "characteristics");
  const Eigen::VectorXd without = force(plain, "characteristics");
  ASSERT_EQ(lumped.size(), chars.size());
  const double peak = lumped.cwiseAbs().maxCoeff();
  const double models = (lumped - chars).norm() / std::sqrt(static_cast<double>(lumped.size())) / peak;
  const double effect = (without - chars).norm() / std::sqrt(static_cast<double>(chars.size())) / peak;
  std::printf("generator with a plug: lumped vs characteristics RMS %.4f of peak; with vs without the plug %.4f\n",
              models, effect);
  EXPECT_LT(models, 0.2 * effect);
}

// Generated with the lumped-mass model at 300 elements (gap_pipe15's pile, hammer and soil, the toe gap
// replaced by a plug), diagnosed with the doctor's default pile model (characteristics, 48 cells per L/c):
// another model, no inverse crime. The plug is screened with the default candidates.
TEST(PilePlug, DoctorNamesThePlugOfAGeneratedRecordAndTheGapShrinks) {
  const double mass = 800.0, damping = 1.0e5;
  const dm::SynthResult gen = dm::RecordGenerator(dm::SynthModel::fromJson(plugModel(mass, damping))).generate();
  ASSERT_EQ(gen.truth.effects.size(), 1u);
  EXPECT_EQ(gen.truth.effects[0]["name"], "plug");
  dm::DiagnoseParams params;
  params.candidates = dm::defaultCandidates();
  params.candidates.push_back(dm::EffectKind::Plug);
  const dm::Diagnosis d = dm::diagnose(dm::condition(gen.record), params);
  ASSERT_EQ(d.status, dm::DiagnosisStatus::Completed);
  ASSERT_FALSE(d.chosen.empty());
  const dm::ModelEffect& first = d.chosen.effects().front();
  std::printf("plug record: named %s (%s); MQ %.4f -> %.4f, gap reduction %.2f; truth m = %.0f kg, c = %.0f N s/m\n",
              dm::toString(first.kind), d.chosen.describe().c_str(), d.baselineQuality(), d.finalQuality(),
              d.gapReduction(), mass, damping);
  EXPECT_EQ(first.kind, dm::EffectKind::Plug);
  EXPECT_GE(d.gapReduction(), 0.4);
  if (first.kind == dm::EffectKind::Plug) {
    EXPECT_NEAR(first.values[0], mass, 0.3 * mass);
  }
}

}  // namespace
