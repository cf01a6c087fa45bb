// The field calculators' declarative specs (core/calc/CalculatorSpec): well formed, defaults within their
// bounds, and evaluate() equal to a direct call of the core/calc and core/statics functions, with the
// spec's defaults where an input is left out.

#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "calc/CalculatorInputError.h"
#include "calc/CalculatorSpec.h"
#include "calc/CriticalDamping.h"
#include "calc/FreeFallSet.h"
#include "calc/ImpactVelocity.h"
#include "calc/PileFrequencies.h"
#include "calc/PileSelection.h"
#include "calc/TimeValueLines.h"
#include "statics/DrivingStresses.h"
#include "units/Units.h"

namespace {

namespace u = dm::units;
using dm::CalculatorSpec;
using dm::CalculatorValues;

//! The results of one evaluate() by key; a key reported twice fails the test.
std::map<std::string, double> run(const CalculatorSpec& spec, const CalculatorValues& values) {
  std::map<std::string, double> out;
  for (const auto& r : spec.evaluate(values)) {
    EXPECT_NE(spec.output(r.key), nullptr) << spec.id() << " reports undeclared " << r.key;
    EXPECT_TRUE(out.emplace(r.key, r.valueSi).second) << spec.id() << " reports " << r.key << " twice";
  }
  return out;
}

double defaultOf(const CalculatorSpec& spec, const std::string& key) {
  const dm::CalculatorInput* in = spec.input(key);
  if (in == nullptr || !in->defaultSi) throw std::logic_error(spec.id() + "/" + key + " has no default");
  return *in->defaultSi;
}

//! Number inputs by key [SI].
CalculatorValues numbers(std::initializer_list<std::pair<const char*, double>> inputs) {
  CalculatorValues values;
  for (const auto& [key, value] : inputs) values.set(key, value);
  return values;
}

TEST(CalculatorSpec, TheSixCalculatorsInTabOrder) {
  std::vector<std::string> ids;
  for (const auto& spec : CalculatorSpec::all()) ids.push_back(spec.id());
  const std::vector<std::string> expected{"frequencies", "impact-velocity", "freefall-set",
                                          "selection",   "damping",         "stresses"};
  EXPECT_EQ(ids, expected);
  EXPECT_EQ(&CalculatorSpec::byId("damping"), &CalculatorSpec::all()[4]);
  EXPECT_THROW((void)CalculatorSpec::byId("no-such"), std::invalid_argument);
}

TEST(CalculatorSpec, InputsAreWellFormedAndDefaultsLieWithinTheirBounds) {
  for (const auto& spec : CalculatorSpec::all()) {
    EXPECT_FALSE(spec.title().empty()) << spec.id();
    EXPECT_FALSE(spec.heading().empty()) << spec.id();
    EXPECT_FALSE(spec.description().empty()) << spec.id();
    EXPECT_FALSE(spec.inputs().empty()) << spec.id();
    EXPECT_FALSE(spec.outputs().empty()) << spec.id();
    for (const auto& in : spec.inputs()) {
      const std::string where = spec.id() + "/" + in.key;
      EXPECT_FALSE(in.label.empty()) << where;
      EXPECT_FALSE(in.help.empty()) << where;
      EXPECT_LE(in.lowerSi, in.upperSi) << where;
      EXPECT_EQ(spec.input(in.key), &in) << where;
      if (in.required) {
        EXPECT_FALSE(in.defaultSi.has_value()) << where << ": required and defaulted";
      }
      if (!in.defaultSi) continue;
      EXPECT_EQ(in.kind, dm::CalculatorInput::Kind::Value) << where;
      EXPECT_TRUE(in.accepts(*in.defaultSi))
          << where << ": default " << *in.defaultSi << " outside (" << in.lowerSi << ", " << in.upperSi << ")";
    }
    for (const auto& out : spec.outputs()) EXPECT_EQ(spec.output(out.key), &out) << spec.id() << "/" << out.key;
  }
}

TEST(CalculatorSpec, BoundsAcceptAndRefuse) {
  const dm::CalculatorInput& length = *CalculatorSpec::byId("frequencies").input("length");  // > 0
  EXPECT_FALSE(length.accepts(0.0));
  EXPECT_TRUE(length.accepts(1e-9));
  EXPECT_FALSE(length.accepts(std::nan("")));
  const dm::CalculatorInput& damping = *CalculatorSpec::byId("selection").input("toe-damping");  // >= 0
  EXPECT_TRUE(damping.accepts(0.0));
  EXPECT_FALSE(damping.accepts(-1e-9));
}

TEST(CalculatorSpec, FrequenciesWithDefaultQuakeAndDensityEqualDirectCalls) {
  // F-60, blow 26-A (App. B.2): L = 60.5 ft, c = 17,000 ft/s, R_u = 242 kip, A = 9.82 in^2.
  const CalculatorSpec& spec = CalculatorSpec::byId("frequencies");
  const double length = 60.5 * u::ft, wave = 17000.0 * u::ft, ru = 242.0 * u::kip, area = 9.82 * u::in2;
  CalculatorValues values = numbers({{"length", length}, {"wave-speed", wave}, {"capacity", ru}, {"area", area}});
  const auto r = run(spec, values);
  const double quake = defaultOf(spec, "quake"), density = defaultOf(spec, "density");
  EXPECT_DOUBLE_EQ(r.at("f1_Hz"), dm::pileNaturalFrequency(length, wave));
  EXPECT_DOUBLE_EQ(r.at("k_s_Npm"), dm::soilStiffness(ru, quake));
  EXPECT_DOUBLE_EQ(r.at("f2_Hz"), dm::soilPileFrequency(ru, quake, area, length, density));
  EXPECT_EQ(r.count("f3_Hz"), 0U);  // no hammer/cushion inputs
  // Given explicitly, other values are used instead of the defaults.
  values.set("quake", 2.0 * quake);
  values.set("density", 0.8 * density);
  const auto other = run(spec, values);
  EXPECT_DOUBLE_EQ(other.at("f2_Hz"), dm::soilPileFrequency(ru, 2.0 * quake, area, length, 0.8 * density));
  EXPECT_NE(other.at("f2_Hz"), r.at("f2_Hz"));
}

TEST(CalculatorSpec, FrequenciesTwoDofEqualsTheHammerCushionSystem) {
  const CalculatorSpec& spec = CalculatorSpec::byId("frequencies");
  CalculatorValues values = numbers({{"length", 20.0},
                                     {"wave-speed", 5000.0},
                                     {"hammer-cushion", 1.6e9},
                                     {"transducer-cushion", 1.3e9},
                                     {"upper-weight", 4.71 * u::kip},
                                     {"lower-weight", 1.10 * u::kip}});
  const auto r = run(spec, values);
  const auto f = dm::HammerCushionSystem{4.71 * u::kip / u::g, 1.10 * u::kip / u::g, 1.6e9, 1.3e9}.frequencies();
  EXPECT_DOUBLE_EQ(r.at("f3_Hz"), f[0]);
  EXPECT_DOUBLE_EQ(r.at("f4_Hz"), f[1]);
  EXPECT_DOUBLE_EQ(r.at("s"), 1.3e9 / 1.6e9);
  EXPECT_DOUBLE_EQ(r.at("r"), 4.71 / 1.10);
}

TEST(CalculatorSpec, SelectionWithDefaultToeDampingEqualsDirectCalls) {
  const CalculatorSpec& spec = CalculatorSpec::byId("selection");
  const double e = 210e9, c = 5000.0, s0 = 1e6, va = 3.0, a = 0.01, vn = 1.0;
  CalculatorValues values = numbers(
      {{"modulus", e}, {"wave-speed", c}, {"capacity", s0}, {"top-velocity", va}, {"area", a}, {"toe-velocity", vn}});
  const auto r = run(spec, values);
  const double dn = defaultOf(spec, "toe-damping");
  EXPECT_DOUBLE_EQ(r.at("min_area_m2"), dm::PileSelection::minimumArea(s0, va, e, c));
  EXPECT_DOUBLE_EQ(r.at("max_toe_velocity_mps"), dm::PileSelection::maxToeVelocity(va, s0, e, a, c));
  EXPECT_EQ(r.at("exceeds_quake"), dm::PileSelection::exceedsQuake(va, s0, e, a, c) ? 1.0 : 0.0);
  EXPECT_DOUBLE_EQ(r.at("required_area_m2"), dm::PileSelection::requiredArea(s0, dn, vn, va, e, c));
  EXPECT_DOUBLE_EQ(r.at("required_top_velocity_mps"), dm::PileSelection::requiredTopVelocity(s0, dn, vn, e, a, c));
  // Nothing to select with: the calculator's own message.
  CalculatorValues bare = numbers({{"modulus", e}, {"wave-speed", c}, {"capacity", s0}});
  EXPECT_THROW((void)spec.evaluate(bare), std::invalid_argument);
}

TEST(CalculatorSpec, ImpactVelocityFreeFallImpulseAndRecordEqualDirectCalls) {
  const CalculatorSpec& spec = CalculatorSpec::byId("impact-velocity");
  const double h = 1.5, weight = 19.6133e3, mass = weight / u::g;
  CalculatorValues values = numbers({{"drop-height", h}});
  auto r = run(spec, values);
  EXPECT_DOUBLE_EQ(r.at("v_free_mps"), dm::freeFallImpactVelocity(h));
  EXPECT_EQ(r.count("v_diesel_mps"), 0U);
  values.set("ram-weight", weight);
  values.set("impulse", 45.0);
  r = run(spec, values);
  EXPECT_DOUBLE_EQ(r.at("v_diesel_mps"), dm::dieselImpactVelocity(h, mass, 45.0));
  // A force record without t_a is integrated to its end.
  CalculatorValues rec = numbers({{"drop-height", h}, {"ram-weight", weight}});
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(5, 0.0, 4e-3), f = t * 1e7;
  rec.setRecord("force-record", t, f);
  r = run(spec, rec);
  EXPECT_DOUBLE_EQ(r.at("impulse_Ns"), dm::forceImpulse(t, f, 4e-3));
  EXPECT_DOUBLE_EQ(r.at("v_diesel_mps"), dm::dieselImpactVelocity(h, mass, t, f, 4e-3));
  rec.set("t-a", 3e-3);
  EXPECT_DOUBLE_EQ(run(spec, rec).at("impulse_Ns"), dm::forceImpulse(t, f, 3e-3));
}

TEST(CalculatorSpec, FreeFallSetAndDampingEqualDirectCalls) {
  CalculatorValues ff = numbers({{"delta-t", 0.054}});
  EXPECT_DOUBLE_EQ(run(CalculatorSpec::byId("freefall-set"), ff).at("u_f_m"), dm::freeFallSet(0.054));

  const double e = 30000.0 * u::ksi, a = 9.82 * u::in2, c = 17000.0 * u::ft;
  CalculatorValues d = numbers({{"modulus", e},
                                {"area", a},
                                {"wave-speed", c},
                                {"toe-damping", 8.0 * u::kipPerFtPerS},
                                {"top-velocity", 10.0 * u::ft},
                                {"top-force", 165.0 * u::kip},
                                {"resistance", 107.0 * u::kip}});
  const auto r = run(CalculatorSpec::byId("damping"), d);
  EXPECT_DOUBLE_EQ(r.at("critical_damping_Nspm"), dm::CriticalDamping::coefficient(e, a, c));
  EXPECT_DOUBLE_EQ(r.at("damping_ratio"), dm::CriticalDamping::ratio(8.0 * u::kipPerFtPerS, e, a, c));
  EXPECT_DOUBLE_EQ(r.at("max_damping_from_velocity_N"), dm::CriticalDamping::maxDampingForce(10.0 * u::ft, e, a, c));
  EXPECT_DOUBLE_EQ(r.at("max_damping_from_force_N"), dm::CriticalDamping::maxDampingForceFromTopForce(165.0 * u::kip));
  EXPECT_DOUBLE_EQ(r.at("uncancelled_force_N"),
                   dm::CriticalDamping::uncancelledImpactForce(165.0 * u::kip, 107.0 * u::kip));
}

TEST(CalculatorSpec, StressesEqualDirectCalls) {
  const double area = 0.01, e = 210e9, c = 5000.0, length = 20.0, depth = 5.0, d2l = 400e3, d2x = 100e3;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(25, 0.0, 12e-3), v = Eigen::VectorXd::Zero(25);
  v[1] = 2.0;
  v[2] = 4.0;
  v[3] = 2.0;
  CalculatorValues values = numbers(
      {{"area", area}, {"delta-2l", d2l}, {"modulus", e}, {"wave-speed", c}, {"length", length}, {"depth", depth}});
  values.setRecord("top-velocity", t, v);
  values.set("delta-2x", d2x);
  const auto r = run(CalculatorSpec::byId("stresses"), values);
  EXPECT_DOUBLE_EQ(r.at("toe_stress_bound_Pa"), dm::DrivingStresses::toeCompressionBound(d2l, area));
  const Eigen::VectorXd s12 = dm::DrivingStresses::freePileStress(t, v, depth, length, c, e);
  const Eigen::VectorXd s13 = dm::DrivingStresses::stressWithResistance(t, v, depth, length, c, e, area, d2l, d2x);
  EXPECT_DOUBLE_EQ(r.at("max_stress_4_12_Pa"), s12.maxCoeff());
  EXPECT_DOUBLE_EQ(r.at("min_stress_4_12_Pa"), s12.minCoeff());
  EXPECT_DOUBLE_EQ(r.at("max_stress_4_13_Pa"), s13.maxCoeff());
  EXPECT_DOUBLE_EQ(r.at("min_stress_4_13_Pa"), s13.minCoeff());
}

//! "key|message" of the CalculatorInputError that evaluate() throws, or "no error".
std::string inputError(const CalculatorSpec& spec, const CalculatorValues& values) {
  try {
    (void)spec.evaluate(values);
  } catch (const dm::CalculatorInputError& e) {
    return e.key() + "|" + e.what();
  }
  return "no error";
}

TEST(CalculatorSpec, MissingUnknownAndNonFiniteInputsAreNamed) {
  const CalculatorSpec& spec = CalculatorSpec::byId("frequencies");
  CalculatorValues values = numbers({{"wave-speed", 5000.0}});
  EXPECT_EQ(inputError(spec, values), "length|Pile length L is required");
  values.set("length", 20.0);
  values.set("capacity", 900e3);  // f2 needs A, which has no default
  EXPECT_EQ(inputError(spec, values), "area|Pile area A is required here");
  values.set("area", std::numeric_limits<double>::infinity());
  EXPECT_EQ(inputError(spec, values), "area|Pile area A must be finite");
  values.set("area", 0.01);
  EXPECT_NO_THROW((void)spec.evaluate(values));
  CalculatorValues unknown = values;
  unknown.set("no-such", 1.0);
  EXPECT_THROW((void)spec.evaluate(unknown), std::invalid_argument);
  CalculatorValues recordAsNumber = numbers({{"drop-height", 1.0}, {"force-record", 1.0}});
  EXPECT_THROW((void)CalculatorSpec::byId("impact-velocity").evaluate(recordAsNumber), std::invalid_argument);
}

TEST(TimeValueLines, ParsesSamplesSkipsHeadersAndNamesBadLines) {
  // Commas, semicolons, tabs and spaces separate; t in ms; values scaled to SI (kN here).
  Eigen::VectorXd t, v;
  dm::parseTimeValueLines("time_ms,force_kN\n0, 0\n\n1;10\n2\t20\r\n# note\n3 30\n", u::kN, "F(t)", t, v);
  ASSERT_EQ(t.size(), 4);
  EXPECT_DOUBLE_EQ(t[3], 3.0 * u::ms);
  EXPECT_DOUBLE_EQ(v[2], 20.0 * u::kN);
  const auto message = [](const std::string& text) {
    Eigen::VectorXd a, b;
    try {
      dm::parseTimeValueLines(text, 1.0, "F(t)", a, b);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("0, 0\n1\n2, 5"), "F(t), line 2: expected two numbers 't (ms), value'");
  EXPECT_EQ(message("0, 0\n1, 2, 3"), "F(t), line 2: expected two numbers 't (ms), value'");
  EXPECT_EQ(message("0, 0\n1, inf"), "F(t), line 2: values must be finite");
  EXPECT_EQ(message("t, F\n0, 0"), "F(t) needs at least 2 samples");
}

}  // namespace
