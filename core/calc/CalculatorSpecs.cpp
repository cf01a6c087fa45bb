// The six field calculators as CalculatorSpec values: the one place their inputs, units, defaults, bounds
// and outputs are defined (deltamatch-cli calc and CalculatorsDialog render them).

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calc/CalculatorSpec.h"
#include "calc/CriticalDamping.h"
#include "calc/FreeFallSet.h"
#include "calc/ImpactVelocity.h"
#include "calc/PileFrequencies.h"
#include "calc/PileSelection.h"
#include "statics/DrivingStresses.h"
#include "units/Units.h"

namespace dm {

namespace {

using Q = units::Quantity;
using Kind = CalculatorInput::Kind;
constexpr double kInf = std::numeric_limits<double>::infinity();

//! The accepted range of an input: (0, inf), [0, inf) or any finite value.
enum class Range { Positive, NonNegative, Any };

CalculatorInput specValue(const char* key, const char* label, Q quantity, Range range, const char* help,
                          bool required = false, std::optional<double> defaultSi = std::nullopt) {
  CalculatorInput in;
  in.key = key;
  in.label = label;
  in.quantity = quantity;
  in.kind = Kind::Value;
  in.required = required;
  in.defaultSi = defaultSi;
  in.lowerSi = range == Range::Any ? -kInf : 0.0;
  in.lowerInclusive = range != Range::Positive;
  in.upperSi = kInf;
  in.help = help;
  return in;
}

CalculatorInput specRecord(const char* key, const char* label, Q quantity, const char* help) {
  CalculatorInput in = specValue(key, label, quantity, Range::Any, help);
  in.kind = Kind::Record;
  return in;
}

// ---- frequencies (B.8)-(B.11) --------------------------------------------------------------------------

void evaluateFrequencies(CalculatorEvaluation& c) {
  const double length = c.si("length");
  c.report("f1_Hz", pileNaturalFrequency(length, c.si("wave-speed")));
  if (c.has("capacity")) {
    const double ru = c.si("capacity"), q = c.si("quake");
    c.report("k_s_Npm", soilStiffness(ru, q));
    c.report("f2_Hz", soilPileFrequency(ru, q, c.si("area"), length, c.si("density")));
  }
  if (c.has("hammer-cushion") || c.has("transducer-cushion") || c.has("upper-weight") || c.has("lower-weight")) {
    HammerCushionSystem sys;
    sys.upperMass_kg = c.si("upper-weight") / units::g;
    sys.lowerMass_kg = c.si("lower-weight") / units::g;
    sys.cushionStiffness_Npm = c.si("hammer-cushion");
    sys.transducerStiffness_Npm = c.si("transducer-cushion");
    const auto f = sys.frequencies();
    c.report("s", sys.transducerStiffness_Npm / sys.cushionStiffness_Npm);
    c.report("r", sys.upperMass_kg / sys.lowerMass_kg);
    c.report("f3_Hz", f[0]);
    c.report("f4_Hz", f[1]);
  }
}

CalculatorSpec frequencySpec() {
  return {
      "frequencies",
      "Frequencies",
      "Pile head frequencies (App. B.2)",
      "Frequencies that can appear on the pile head record (App. B.2): the free pile f1 = c/(4L) (B.8); with "
      "R_u and A the pile mass on the soil spring k_s = R_u/q (B.9), f2 (B.10); with the four hammer/cushion "
      "values the two modes f3, f4 of the 2-DOF system (B.11).",
      {
          specValue("length", "Pile length L", Q::Length, Range::Positive, "f1 (B.8), f2 (B.10)", true),
          specValue("wave-speed", "Wave speed c", Q::Velocity, Range::Positive, "f1 (B.8)", true),
          specValue("capacity", "Ultimate capacity R_u", Q::Force, Range::Positive, "gives k_s (B.9) and f2 (B.10)"),
          specValue("area", "Pile area A", Q::Area, Range::Positive, "for f2 (B.10)"),
          specValue("density", "Pile density \u03C1", Q::Density, Range::Positive, "for f2 (B.10); steel unless given",
                    false, 490.0 * units::pcf),
          specValue("quake", "Quake q", Q::SmallLength, Range::Positive, "for k_s (B.9) and f2 (B.10)", false,
                    0.12 * units::inch),
          specValue("hammer-cushion", "Hammer cushion stiffness k", Q::Stiffness, Range::Positive,
                    "gives f3, f4 (B.11)"),
          specValue("transducer-cushion", "Transducer cushion stiffness k_c", Q::Stiffness, Range::Positive,
                    "for f3, f4 (B.11)"),
          specValue("upper-weight", "Upper weight r m g (ram, anvil)", Q::Force, Range::Positive,
                    "upper mass as weight, for f3, f4 (B.11)"),
          specValue("lower-weight", "Lower weight m g (capblock, adaptor)", Q::Force, Range::Positive,
                    "lower mass as weight, for f3, f4 (B.11)"),
      },
      {
          {"f1_Hz", "f1 = c/(4L), free pile (B.8)", Q::Frequency},
          {"k_s_Npm", "k_s = R_u/q, soil stiffness (B.9)", Q::Stiffness},
          {"f2_Hz", "f2, pile mass on soil spring (B.10)", Q::Frequency},
          {"s", "s = k_c/k", Q::None},
          {"r", "r = m1/m2", Q::None},
          {"f3_Hz", "f3, hammer/cushion 2-DOF, mode 1 (B.11)", Q::Frequency},
          {"f4_Hz", "f4, hammer/cushion 2-DOF, mode 2 (B.11)", Q::Frequency},
      },
      evaluateFrequencies};
}

// ---- impact-velocity (B.5), (B.6) ----------------------------------------------------------------------

void evaluateImpactVelocity(CalculatorEvaluation& c) {
  const double h = c.si("drop-height");
  c.report("v_free_mps", freeFallImpactVelocity(h));
  const bool haveImpulse = c.has("impulse"), haveRecord = c.has("force-record");
  if (haveImpulse && haveRecord)
    throw std::invalid_argument("give the precompression impulse or the force record, not both");
  if (!haveImpulse && !haveRecord) {
    if (c.has("ram-weight") || c.has("t-a"))
      throw std::invalid_argument("(B.6) needs the precompression impulse or the force record");
    return;
  }
  const double ramMass = c.si("ram-weight") / units::g;
  double impulse = 0.0;
  if (haveImpulse) {
    impulse = c.si("impulse");
  } else {
    Eigen::VectorXd t, f;
    c.record("force-record", t, f);
    impulse = forceImpulse(t, f, c.has("t-a") ? c.si("t-a") : t[t.size() - 1]);
  }
  c.report("impulse_Ns", impulse);
  c.report("v_loss_mps", impulse / ramMass);
  c.report("v_diesel_mps", dieselImpactVelocity(h, ramMass, impulse));
}

CalculatorSpec impactSpec() {
  return {"impact-velocity",
          "Impact velocity",
          "Hammer impact velocity (App. B.1)",
          "Hammer impact velocity (App. B.1): free fall max v_h = sqrt(2 h g) (B.5); with the ram weight and the "
          "precompression impulse (or the force record, integrated to t_a) the Diesel hammer's velocity (B.6).",
          {
              specValue("drop-height", "Ram drop height h", Q::Length, Range::NonNegative,
                        "max v_h = sqrt(2 h g) (B.5)", true),
              specValue("ram-weight", "Ram weight M_h g", Q::Force, Range::Positive, "for (B.6)"),
              specValue("impulse", "Precompression impulse \u222B F dt", Q::Impulse, Range::NonNegative,
                        "int_0^t_a F dt of the precompression force (for B.6); or give the force record"),
              specRecord("force-record", "Precompression force F(t)", Q::Force,
                         "the precompression force, integrated to t_a (for B.6); or give the impulse"),
              specValue("t-a", "Start t_a of the dynamic record", Q::Time, Range::Any,
                        "on the force record's time axis (default: its end)"),
          },
          {
              {"v_free_mps", "max v_h = sqrt(2 h g), free fall (B.5)", Q::Velocity},
              {"impulse_Ns", "int F dt, precompression impulse", Q::Impulse},
              {"v_loss_mps", "velocity lost to precompression", Q::Velocity},
              {"v_diesel_mps", "max v_h, Diesel with precompression (B.6)", Q::Velocity},
          },
          evaluateImpactVelocity};
}

// ---- freefall-set (B.7) --------------------------------------------------------------------------------

void evaluateFreefallSet(CalculatorEvaluation& c) { c.report("u_f_m", freeFallSet(c.si("delta-t"))); }

CalculatorSpec freefallSpec() {
  return {"freefall-set",
          "Free-fall set",
          "Hammer cylinder free fall (App. B.1)",
          "Set from the free fall of a single acting Diesel hammer's cylinder between the piston impact and its "
          "own impact, \u0394T apart in the record: u_f = g \u0394T\u00B2/2 (B.7).",
          {specValue("delta-t", "Time \u0394T between piston and cylinder impacts", Q::Time, Range::NonNegative,
                     "u_f = g dT^2 / 2 (B.7)", true)},
          {{"u_f_m", "u_f = g dT^2 / 2 (B.7)", Q::SmallLength}},
          evaluateFreefallSet};
}

// ---- selection (4.1)-(4.4) -----------------------------------------------------------------------------

void evaluateSelection(CalculatorEvaluation& c) {
  const double e = c.si("modulus"), wave = c.si("wave-speed"), s0 = c.si("capacity");
  const double dn = c.si("toe-damping");
  bool any = false;
  if (c.has("top-velocity")) {
    const double va = c.si("top-velocity");
    c.report("min_area_m2", PileSelection::minimumArea(s0, va, e, wave));
    any = true;
    if (c.has("area")) {
      const double a = c.si("area");
      c.report("max_toe_velocity_mps", PileSelection::maxToeVelocity(va, s0, e, a, wave));
      c.note("exceeds_quake", PileSelection::exceedsQuake(va, s0, e, a, wave));
    }
    if (c.has("toe-velocity"))
      c.report("required_area_m2", PileSelection::requiredArea(s0, dn, c.si("toe-velocity"), va, e, wave));
  }
  if (c.has("area") && c.has("toe-velocity")) {
    c.report("required_top_velocity_mps",
             PileSelection::requiredTopVelocity(s0, dn, c.si("toe-velocity"), e, c.si("area"), wave));
    any = true;
  }
  if (!any) throw std::invalid_argument("give max v_A, or the area A with max v_n");
}

CalculatorSpec selectionSpec() {
  return {
      "selection",
      "Pile & hammer selection",
      "Pile and hammer selection (Ch. IV.1 (ii))",
      "Pile and hammer selection (Ch. IV.1 (ii)): with max v_A the area bound (4.3); with A also the toe "
      "velocity (4.1) and the set condition (4.2); with max v_n the required area (4.4), and with A and "
      "max v_n the required top velocity ((4.4) solved for max v_A).",
      {
          specValue("modulus", "Pile modulus E", Q::Modulus, Range::Positive, "(4.1)-(4.4)", true),
          specValue("wave-speed", "Wave speed c", Q::Velocity, Range::Positive, "(4.1)-(4.4)", true),
          specValue("capacity", "Desired ultimate capacity S_0*", Q::Force, Range::NonNegative, "(4.1)-(4.4)", true),
          specValue("top-velocity", "Max pile top velocity max v_A", Q::Velocity, Range::NonNegative,
                    "gives (4.3); with A (4.1), (4.2)"),
          specValue("area", "Pile area A", Q::Area, Range::Positive,
                    "for (4.1), (4.2); with max v_n the hammer for (4.4)"),
          specValue("toe-velocity", "Desired max toe velocity max v_n", Q::Velocity, Range::NonNegative, "for (4.4)"),
          specValue("toe-damping", "Toe damping d_n", Q::Damping, Range::NonNegative, "for (4.4)", false, 0.0),
      },
      {
          {"min_area_m2", "min area A > (c/2E) S0*/max v_A (4.3)", Q::Area},
          {"max_toe_velocity_mps", "max v_n = 2 max v_A - (c/EA) S0 (4.1)", Q::Velocity},
          {"exceeds_quake", "2 max v_A > (c/EA) S0* (4.2)", Q::None, true},
          {"required_area_m2", "required area A (4.4)", Q::Area},
          {"required_top_velocity_mps", "required max v_A, (4.4) solved for v_A", Q::Velocity},
      },
      evaluateSelection};
}

// ---- damping (4.9), (4.10) -----------------------------------------------------------------------------

void evaluateDamping(CalculatorEvaluation& c) {
  const double e = c.si("modulus"), a = c.si("area"), wave = c.si("wave-speed");
  c.report("critical_damping_Nspm", CriticalDamping::coefficient(e, a, wave));
  if (c.has("toe-damping")) c.report("damping_ratio", CriticalDamping::ratio(c.si("toe-damping"), e, a, wave));
  if (c.has("top-velocity"))
    c.report("max_damping_from_velocity_N", CriticalDamping::maxDampingForce(c.si("top-velocity"), e, a, wave));
  if (c.has("top-force")) {
    const double fa = c.si("top-force");
    c.report("max_damping_from_force_N", CriticalDamping::maxDampingForceFromTopForce(fa));
    if (c.has("resistance"))
      c.report("uncancelled_force_N", CriticalDamping::uncancelledImpactForce(fa, c.si("resistance")));
  } else if (c.has("resistance")) {
    throw std::invalid_argument("S_0 + max D needs the pile top force F_A(t_m)");
  }
}

CalculatorSpec dampingSpec() {
  return {
      "damping",
      "Critical damping",
      "Critical toe damping (Ch. IV.1 (iii))",
      "Critical toe damping d_n = EA/c (Ch. IV.1 (iii)), the damping ratio of Table (4.1), the maximum toe "
      "damping force from max v_A (4.9) or F_A(t_m) (4.10), and the part of F_A(t_m) not cancelled by the "
      "resistance S_0 + max D.",
      {
          specValue("modulus", "Pile modulus E", Q::Modulus, Range::Positive, "critical d_n = EA/c", true),
          specValue("area", "Pile area A", Q::Area, Range::Positive, "critical d_n = EA/c", true),
          specValue("wave-speed", "Wave speed c", Q::Velocity, Range::Positive, "critical d_n = EA/c", true),
          specValue("toe-damping", "Toe damping d_n", Q::Damping, Range::NonNegative, "gives d_n c/EA (Table 4.1)"),
          specValue("top-velocity", "Max pile top velocity max v_A", Q::Velocity, Range::NonNegative,
                    "gives max D_n (4.9)"),
          specValue("top-force", "Pile top force F_A(t_m)", Q::Force, Range::NonNegative, "gives max D_n (4.10)"),
          specValue("resistance", "S_0 + max D from analysis", Q::Force, Range::NonNegative, "compared with F_A(t_m)"),
      },
      {
          {"critical_damping_Nspm", "critical d_n = EA/c", Q::Damping},
          {"damping_ratio", "d_n / (EA/c) (Table 4.1)", Q::None},
          {"max_damping_from_velocity_N", "max D_n = max v_A EA/c (4.9)", Q::Force},
          {"max_damping_from_force_N", "max D_n = F_A(t_m) (4.10)", Q::Force},
          {"uncancelled_force_N", "F_A(t_m) - (S_0 + max D), uncancelled", Q::Force},
      },
      evaluateDamping};
}

// ---- stresses (4.11)-(4.13) ----------------------------------------------------------------------------

void evaluateStresses(CalculatorEvaluation& c) {
  // The formulas assume a uniform pile (E, A, c constant).
  const double area = c.si("area"), deltaTip = c.si("delta-2l");
  c.report("toe_stress_bound_Pa", DrivingStresses::toeCompressionBound(deltaTip, area));
  if (!c.has("top-velocity")) {
    if (c.has("delta-2x")) throw std::invalid_argument("(4.13) needs the top velocity v_A(t)");
    return;
  }
  const double e = c.si("modulus"), wave = c.si("wave-speed"), length = c.si("length"), depth = c.si("depth");
  Eigen::VectorXd t, v;
  c.record("top-velocity", t, v);
  const Eigen::VectorXd s12 = DrivingStresses::freePileStress(t, v, depth, length, wave, e);
  if (s12.size() == 0) throw std::invalid_argument("(4.12): the top velocity record starts after (2L + x)/c");
  c.report("max_stress_4_12_Pa", s12.maxCoeff());
  c.report("min_stress_4_12_Pa", s12.minCoeff());
  if (c.has("delta-2x")) {
    const Eigen::VectorXd s13 =
        DrivingStresses::stressWithResistance(t, v, depth, length, wave, e, area, deltaTip, c.si("delta-2x"));
    c.report("max_stress_4_13_Pa", s13.maxCoeff());
    c.report("min_stress_4_13_Pa", s13.minCoeff());
  }
}

CalculatorSpec stressSpec() {
  return {
      "stresses",
      "Driving stresses",
      "Driving stresses (Ch. IV.1 (iv)); compression positive",
      "Driving stresses (Ch. IV.1 (iv)), compression positive: the toe stress bound \u0394(t_m + 2L/c)/(2A) "
      "(4.11); with E, c, L, x and the top velocity v_A(t) the extreme stresses at depth x without resistance "
      "(4.12), and with \u0394(t_m + 2x/c) with resistance (4.13).",
      {
          specValue("area", "Pile area A", Q::Area, Range::Positive, "(4.11), (4.13)", true),
          specValue("delta-2l", "Measured \u0394(t_m + 2L/c)", Q::Force, Range::Any, "toe stress bound (4.11); (4.13)",
                    true),
          specValue("modulus", "Pile modulus E", Q::Modulus, Range::Positive, "for (4.12), (4.13)"),
          specValue("wave-speed", "Wave speed c", Q::Velocity, Range::Positive, "for (4.12), (4.13)"),
          specValue("length", "Pile length L", Q::Length, Range::Positive, "for (4.12), (4.13)"),
          specValue("depth", "Depth x below the top", Q::Length, Range::NonNegative, "for (4.12), (4.13); 0 <= x <= L"),
          specRecord("top-velocity", "Top velocity v_A(t)", Q::Velocity,
                     "pile top velocity from impact on (t = 0 at impact): gives (4.12)"),
          specValue("delta-2x", "Measured \u0394(t_m + 2x/c)", Q::Force, Range::Any,
                    "with v_A(t) and x < L: gives (4.13)"),
      },
      {
          {"toe_stress_bound_Pa", "toe stress bound Delta/(2A) (4.11)", Q::Stress},
          {"max_stress_4_12_Pa", "largest sigma, no resistance (4.12)", Q::Stress},
          {"min_stress_4_12_Pa", "smallest sigma, no resistance (4.12)", Q::Stress},
          {"max_stress_4_13_Pa", "largest sigma, with resistance (4.13)", Q::Stress},
          {"min_stress_4_13_Pa", "smallest sigma, with resistance (4.13)", Q::Stress},
      },
      evaluateStresses};
}

}  // namespace

const std::vector<CalculatorSpec>& CalculatorSpec::all() {
  static const std::vector<CalculatorSpec> specs{frequencySpec(), impactSpec(),  freefallSpec(),
                                                 selectionSpec(), dampingSpec(), stressSpec()};
  return specs;
}

}  // namespace dm
