// PDA quantities (issue #15): against closed forms on constructed waves and against the generator's
// true signals on a synthetic blow.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "TestHelpers.h"
#include "quality/ChannelSignals.h"
#include "quality/PdaQuantities.h"
#include "record/Conditioning.h"
#include "simplified/SimplifiedMethods.h"
#include "synth/RecordGenerator.h"
#include "synth/SynthModel.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

//! A uniform pile and one half-sine input wave WD of peak P and duration T from t = 0, reflected at the
//! toe with coefficient r (r = -1 free, +1 fixed): WU(t) = r WD(t - 2L/c); F = WD + WU, v = (WD - WU) / Z.
struct Waves {
  double L = 10.0, area = 0.01, E = 2.1e11, rho = 7850.0;
  double P = 2.0e6, T = 1.0e-3, dt = 1.0e-5;
  dm::BlowSignals blow(double r) const {
    dm::BlowSignals b;
    b.pile = dm::PileModel::uniform(L, area, E, rho);
    b.impedance_Nspm = b.pile.impedanceAtTop();
    b.travelTime_s = b.pile.travelTime();
    const double z = b.impedance_Nspm;
    const int n = static_cast<int>(std::lround(6.0 * b.twoLoverC() / dt)) + 51;
    b.t.resize(n);
    b.force.resize(n);
    b.velocity.resize(n);
    b.acceleration = Eigen::VectorXd::Zero(n);
    b.displacement.resize(n);
    const auto wd = [&](double t) { return t > 0.0 && t < T ? P * std::sin(kPi * t / T) : 0.0; };
    for (int i = 0; i < n; ++i) {
      const double t = (i - 50) * dt;
      b.t(i) = t;
      const double down = wd(t);
      const double up = r * wd(t - b.twoLoverC());
      b.force(i) = down + up;
      b.velocity(i) = (down - up) / z;
      // Displacement: closed-form integral of v.
      const auto integral = [&](double s) {
        if (s <= 0.0) return 0.0;
        if (s >= T) return 2.0 * P * T / (kPi * z);
        return P * T / (kPi * z) * (1.0 - std::cos(kPi * s / T));
      };
      b.displacement(i) = integral(t) - r * integral(t - b.twoLoverC());
    }
    b.tMaxVelocity_s = 0.5 * T;
    return b;
  }
};

TEST(PdaQuantities, ClosedFormsOfAFreeToe) {
  const Waves w;
  const dm::BlowSignals b = w.blow(-1.0);
  const dm::PdaQuantities q = dm::PdaQuantities::compute(b, nullptr);
  const double z = b.impedance_Nspm;
  EXPECT_TRUE(dm::test::relClose(q.fmx_N, w.P, 1e-3));
  EXPECT_TRUE(dm::test::relClose(q.vmx_mps, w.P / z, 1e-3));
  // Rigid-body set of a free pile: twice the displacement of one half-sine.
  EXPECT_TRUE(dm::test::relClose(q.dfn_m, 4.0 * w.P * w.T / (kPi * z), 1e-6));
  EXPECT_TRUE(dm::test::relClose(q.dmx_m, q.dfn_m, 1e-9));
  // Energy of the input wave: int WD^2 / Z dt = P^2 T / (2 Z); the free toe sends it back as kinetic energy.
  EXPECT_TRUE(dm::test::relClose(q.emx_J, w.P * w.P * w.T / (2.0 * z), 1e-3));
  // The reflected tension wave meets no compression: TSX = P / A; nothing presses on a free toe.
  EXPECT_TRUE(dm::test::relClose(q.tsx_Pa, w.P / w.area, 1e-3));
  EXPECT_NEAR(q.csb_Pa, 0.0, 1e-3 * w.P / w.area);  // linear interpolation of WU at t + 2L/c
  EXPECT_TRUE(dm::test::relClose(q.csx_Pa, w.P / w.area, 1e-3));
  EXPECT_DOUBLE_EQ(q.bta, 1.0);  // uniform pile: no drop of WU before 2L/c
}

TEST(PdaQuantities, ClosedFormsOfAFixedToe) {
  const Waves w;
  const dm::PdaQuantities q = dm::PdaQuantities::compute(w.blow(1.0), nullptr);
  EXPECT_TRUE(dm::test::relClose(q.csb_Pa, 2.0 * w.P / w.area, 1e-3));  // the toe force doubles
  EXPECT_NEAR(q.tsx_Pa, 0.0, 1e-9 * w.P / w.area);                      // no tension anywhere
  EXPECT_DOUBLE_EQ(q.bta, 1.0);
}

nlohmann::json model(const char* file) {
  std::ifstream in(dm::test::sourcePath(file));
  return nlohmann::json::parse(in);
}

TEST(PdaQuantities, MatchTheTrueSignalsOfAGeneratedBlow) {
  // Without gauge noise, so that the double integration of the record does not random-walk away from the
  // truth (0.2 mm over 10 L/c with the default noise); gains and offsets stay.
  nlohmann::json m = model("data/faults/models/clean_conc16.json");
  m["record"]["force_noise"] = 0.0;
  m["record"]["accel_noise"] = 0.0;
  const dm::SynthResult res = dm::RecordGenerator(dm::SynthModel::fromJson(m)).generate();
  const dm::BlowSignals blow = dm::condition(res.record);
  const dm::ChannelSignals ch = dm::ChannelSignals::of(res.record, blow);
  dm::PdaOptions o;
  o.caseDamping = 0.4;
  o.ratedEnergy_J = res.truth.ramEnergy_J;
  const dm::PdaQuantities q = dm::PdaQuantities::compute(blow, &ch, o);
  const dm::SynthHistory& s = res.signals;
  const double area = res.truth.pile.segments().front().area_m2;
  EXPECT_TRUE(dm::test::relClose(q.fmx_N, s.force_N.maxCoeff(), 0.01));
  EXPECT_TRUE(dm::test::relClose(q.csx_Pa, s.force_N.maxCoeff() / area, 0.01));
  EXPECT_TRUE(dm::test::relClose(q.vmx_mps, res.truth.maxTopVelocity_mps, 0.01));
  // DMX and DFN by hand: the trapezoid integral of the true gauge velocity from impact.
  const auto j0 = static_cast<Eigen::Index>(std::lround(res.truth.impactTime_s / (s.time_s(1) - s.time_s(0))));
  double u = 0.0;
  double uMax = 0.0;
  for (Eigen::Index k = j0 + 1; k < s.time_s.size(); ++k) {
    u += 0.5 * (s.velocity_mps(k) + s.velocity_mps(k - 1)) * (s.time_s(k) - s.time_s(k - 1));
    uMax = std::max(uMax, u);
  }
  std::printf("DMX %.4g mm (true %.4g), DFN %.4g mm (true %.4g, generator %.4g)\n", q.dmx_m * 1e3, uMax * 1e3,
              q.dfn_m * 1e3, u * 1e3, res.truth.finalTopDisplacement_m * 1e3);
  EXPECT_TRUE(dm::test::relClose(q.dmx_m, uMax, 0.01));
  EXPECT_TRUE(dm::test::relClose(q.dfn_m, u, 0.01));
  // EMX by hand: Simpson's rule on the true force and velocity from impact (an independent quadrature).
  const auto i0 = static_cast<Eigen::Index>(std::lround(res.truth.impactTime_s / (s.time_s(1) - s.time_s(0))));
  const double h = s.time_s(1) - s.time_s(0);
  double best = 0.0;
  for (Eigen::Index k = i0 + 2; k < s.time_s.size(); k += 2) {
    double e = 0.0;
    for (Eigen::Index j = i0; j + 2 <= k; j += 2)
      e += h / 3.0 *
           (s.force_N(j) * s.velocity_mps(j) + 4.0 * s.force_N(j + 1) * s.velocity_mps(j + 1) +
            s.force_N(j + 2) * s.velocity_mps(j + 2));
    best = std::max(best, e);
  }
  EXPECT_TRUE(dm::test::relClose(q.emx_J, best, 0.01));
  ASSERT_TRUE(q.etr);
  EXPECT_TRUE(dm::test::relClose(*q.etr, q.emx_J / res.truth.ramEnergy_J, 1e-12));
  EXPECT_LT(*q.etr, 1.0);  // the pile cannot receive more than the ram had
  // RSP and RMX are the Case Method of core/simplified.
  ASSERT_TRUE(q.rsp_N && q.rmx_N);
  EXPECT_DOUBLE_EQ(*q.rsp_N, dm::caseRsp(blow, 0.4));
  EXPECT_DOUBLE_EQ(*q.rmx_N, dm::caseRmx(blow, 0.4).rmx_N);
  EXPECT_GE(q.csi_Pa, q.csx_Pa);
  EXPECT_DOUBLE_EQ(q.bta, 1.0);  // uniform pile
  const nlohmann::json j = q.toJson();
  for (const char* key : {"FMX_N", "VMX_mps", "DMX_m", "DFN_m", "EMX_J", "ETR", "CSX_Pa", "CSI_Pa", "CSB_Pa", "TSX_Pa",
                          "BTA", "BTA_depth_m", "RSP_N", "RMX_N"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(PdaQuantities, BtaFindsAnImpedanceReductionAndItsDepth) {
  nlohmann::json m = model("data/faults/models/clean_conc16.json");
  // 16 m pile whose lower 6 m have 3/4 of the area: beta = 0.75 at 10 m; light shaft so the drop is clean.
  m["pile"]["segments"] = {{{"length_m", 10.0}, {"area_m2", 0.09}, {"modulus_GPa", 38.0}, {"density_kgpm3", 2450.0}},
                           {{"length_m", 6.0}, {"area_m2", 0.0675}, {"modulus_GPa", 38.0}, {"density_kgpm3", 2450.0}}};
  m["soil"]["shaft"]["ultimate_kN"] = 60;
  const dm::SynthResult res = dm::RecordGenerator(dm::SynthModel::fromJson(m)).generate();
  const dm::BlowSignals blow = dm::condition(res.record);
  const dm::PdaQuantities q = dm::PdaQuantities::compute(blow, nullptr);
  std::printf("BTA %.3f at %.2f m (true 0.75 at 10 m)\n", q.bta, q.btaDepth_m.value_or(-1.0));
  // beta flags the reduction. With the shaft's resistance and damping below 10 m filling part of the drop,
  // it reads high (0.83 here, with the correction for the resistance above).
  EXPECT_LT(q.bta, 0.9);
  EXPECT_GT(q.bta, 0.7);
  ASSERT_TRUE(q.btaDepth_m);
  // Within one element of a 20-element match model.
  EXPECT_NEAR(*q.btaDepth_m, 10.0, 16.0 / 20.0);

  // The closed form: without soil, the drop is the reflection of the input at the step,
  // r = (Z2 - Z1) / (Z2 + Z1), and beta = Z2 / Z1 = 0.75 within 1 %.
  m["soil"]["shaft"]["ultimate_kN"] = 0;
  m["soil"]["shaft"]["damping_Z"] = 0;
  m["soil"]["toe"]["ultimate_kN"] = 0;
  m["soil"]["toe"]["damping_Z"] = 0;
  const dm::BlowSignals free = dm::condition(dm::RecordGenerator(dm::SynthModel::fromJson(m)).generate().record);
  const dm::PdaQuantities f = dm::PdaQuantities::compute(free, nullptr);
  std::printf("BTA without soil %.4f at %.2f m (true 0.75 at 10 m)\n", f.bta, f.btaDepth_m.value_or(-1.0));
  EXPECT_NEAR(f.bta, 0.75, 0.0075);
  ASSERT_TRUE(f.btaDepth_m);
  EXPECT_NEAR(*f.btaDepth_m, 10.0, 16.0 / 20.0);
}

}  // namespace
