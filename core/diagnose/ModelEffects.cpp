#include "diagnose/ModelEffects.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pile/LumpedPile.h"

namespace dm {

void EffectInfo::bounds(double length_m, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const auto n = static_cast<Eigen::Index>(parameters.size());
  lower.resize(n);
  upper.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const EffectParameter& p = parameters[static_cast<std::size_t>(k)];
    const double f = p.depthFraction ? length_m : 1.0;
    lower(k) = p.lower * f;
    upper(k) = p.upper * f;
  }
}

std::string formatEffectValue(double value, const EffectParameter& p, units::System system) {
  std::ostringstream s;
  s.precision(3);
  const bool us = system == units::System::US;
  if (p.unit == "s") {
    s << value * 1e3 << " ms";
  } else if (p.unit == "m" && std::fabs(value) < 0.1) {
    if (us)
      s << value / units::inch << " in";
    else
      s << value * 1e3 << " mm";
  } else if (p.unit == "m" && us) {
    s << value / units::ft << " ft";
  } else if (p.unit == "N") {
    s << (us ? value / units::kip : value / units::kN) << (us ? " kip" : " kN");
  } else {
    s << value << (p.unit.empty() ? "" : " " + p.unit);
  }
  return s.str();
}

const std::vector<EffectInfo>& effectCatalogue() {
  static const std::vector<EffectInfo> catalogue = {
      {EffectKind::SignalLag,
       "signal_lag",
       "the measured force lags the true force by tau (filters or gauge conditioning differ between the force "
       "and the acceleration channels); the model compares F(t - tau)",
       {{"tau",
         "s",
         -0.5e-3,
         0.5e-3,
         1e-4,
         false,
         0.0,
         "|tau| below 0.1 ms when the force and motion channels are conditioned alike; more points to the filters",
         {},
         0.02e-3}},
       "at impact: the rise of F leads or trails Z v",
       "the amplifier and filter settings of the force and acceleration channels, and the gauge bolts"},
      {EffectKind::DampingDrop,
       "damping_drop",
       "at each resistance location, once the local pile velocity has passed its first maximum, the damping "
       "coefficient becomes r d (damping that collapses in cohesive soils, Ch. IV.2)",
       {{"r", "", 0.0, 0.95, 1.0, false, 0.95, "r = 0.2 to 0.7 in soft cohesive soils", {}, 0.1}},
       "after the velocity maximum: the force falls faster than the model's skin damping allows",
       "the soil log for soft clays and silts; compare restrike blows, where set-up changes the damping"},
      {EffectKind::UnloadingQuake,
       "unloading_quake",
       "unloading and reloading follow the stiffness S0/(C q) instead of S0/q: the soil unloads over a "
       "shorter quake than it loaded (App. C)",
       {{"C", "", 0.1, 1.0, 1.0, false, 1.0, "C = 0.3 to 0.8", {}, 0.1}},
       "after unloading: the tail of the record beyond t_m + 2L/c",
       "the final set against the maximum displacement (the rebound), and the toe soil type"},
      {EffectKind::Hardening,
       "hardening",
       "beyond the quake the static resistance keeps rising with stiffness h S0/q instead of staying at S0 "
       "(strength gain of dense or dilatant soil)",
       {{"h", "", 0.0, 1.0, 1.0, false, 0.0, "h = 0.02 to 0.3", {}, 0.02}},
       "around 2L/c and later: the resistance keeps growing with the penetration",
       "static load test curves that do not plateau; dense sands and gravels at the toe"},
      {EffectKind::ToeGap,
       "toe_gap",
       "the toe resistance (static and damping) acts on u_toe - g and only once u_toe > g: the toe first "
       "closes a gap (loosened soil, an open-ended or damaged toe)",
       {{"g", "m", 0.0, 0.01, 1e-3, false, 0.0, "g = 1 to 6 mm", {}, 0.3e-3}},
       "around 2L/c: the toe reflection arrives late and steep",
       "the previous blow's rebound, soft soil below the toe, and the toe's condition after extraction"},
      {EffectKind::ImpedanceChange,
       "impedance_change",
       "from depth x down the pile impedance EA/c is ratio x nominal (splice, taper, damage, a cross-section "
       "change)",
       // The reflection of a section change is sharp in x: the scan steps x by 5 % of L.
       {{"x",
         "m",
         0.05,
         0.95,
         1.0,
         true,
         0.5,
         "x at a splice or a section change of the pile log",
         {0.0, 0.0556, 0.111, 0.167, 0.222, 0.278, 0.333, 0.389, 0.444, 0.5, 0.556, 0.611, 0.667, 0.722, 0.778, 0.833,
          0.889, 0.944, 1.0},
         0.0},
        {"ratio",
         "",
         0.3,
         3.0,
         1.0,
         false,
         1.0,
         "ratio 0.5 to 2 for real section changes; < 0.8 may be damage",
         {0.074, 0.148, 0.222, 0.296, 0.370, 0.444, 0.556, 0.741},
         0.1}},
       "before 2L/c: a reflection at 2x/c after t_m that no soil element explains",
       "the pile log (splices, section changes), the driving record for a sudden drop in resistance, and "
       "the pile for damage"},
      {EffectKind::SmithDamping,
       "smith_damping",
       "damping in Smith's form D = J S(t) v, J = d/S0, instead of the linear viscous D = d v: the damping "
       "grows with the mobilised shear",
       {},
       "before 2L/c: the early part of the skin response, where S(t) is still small",
       "compare with the Smith J values of the wave-equation analysis used for the driving criteria"},
      {EffectKind::RadiationDamping,
       "radiation_damping",
       "a soil mass behind each skin spring and dashpot, held by a support damper (the soil around the "
       "pile moves with it and radiates energy, as CAPWAP offers)",
       {{"mass_ratio", "", 0.1, 5.0, 1.0, false, 0.1, "soil mass 0.5 to 2 times the pile mass", {}, 0.0},
        {"support", "", 0.1, 20.0, 1.0, false, 20.0, "support damping 1 to 10 times m c/L", {}, 0.0}},
       "before 2L/c: skin resistance that builds up later and smoother than a spring does",
       "the soil stiffness (shear wave velocity) around the shaft"},
      {EffectKind::ResidualForce,
       "residual_force",
       "the toe starts the blow with a locked-in force rho S_toe from the previous blow, held by negative "
       "skin friction",
       {{"rho", "", 0.0, 0.9, 1.0, false, 0.0, "rho = 0.1 to 0.5 in long friction piles", {}, 0.05}},
       "around 2L/c: the toe yields early and the skin late",
       "whether the gauges were zeroed between blows; long piles in dense soils keep residual forces"},
      {EffectKind::Plug,
       "plug",
       "a soil plug inside an open-ended pipe pile moves with the toe: its mass m adds m a to the toe force, "
       "and a dashpot c adds c v (the plug's friction on the pipe wall); a bar ending in a mass reflects a "
       "step as 2 F_i exp(-(Z + c) t / m) at the toe",
       {{"mass", "kg", 0.0, 5000.0, 500.0, false, 0.0, "m = rho_soil A_inside L_plug, up to a few tonnes", {}, 25.0},
        {"damping", "N s/m", 0.0, 1.0e6, 1.0e5, false, 0.0, "c below the pile impedance EA/c", {}, 0.0}},
       "around 2L/c: the toe reflection rises slowly and late, as from a mass, not a spring",
       "whether the pile is open-ended, and the plug height measured inside the pipe after driving"},
  };
  return catalogue;
}

const EffectInfo& effectInfo(EffectKind kind) {
  for (const EffectInfo& e : effectCatalogue())
    if (e.kind == kind) return e;
  throw std::invalid_argument("unknown effect kind");
}

const char* toString(EffectKind kind) { return effectInfo(kind).name.c_str(); }

EffectKind parseEffectKind(const std::string& name) {
  std::string known;
  for (const EffectInfo& e : effectCatalogue()) {
    if (e.name == name) return e.kind;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("unknown effect '" + name + "' (known: " + known + ")");
}

void ModelEffect::validate(double length_m) const {
  const EffectInfo& info = effectInfo(kind);
  if (values.size() != info.parameters.size())
    throw std::invalid_argument(info.name + " takes " + std::to_string(info.parameters.size()) + " parameter(s), got " +
                                std::to_string(values.size()));
  Eigen::VectorXd lo, hi;
  info.bounds(length_m, lo, hi);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double v = values[k];
    const auto kk = static_cast<Eigen::Index>(k);
    if (!std::isfinite(v) || v < lo(kk) - 1e-12 * std::fabs(lo(kk)) || v > hi(kk) + 1e-12 * std::fabs(hi(kk))) {
      std::ostringstream s;
      s << info.name << ": " << info.parameters[k].name << " = " << v << " is outside [" << lo(kk) << ", " << hi(kk)
        << "]";
      throw std::invalid_argument(s.str());
    }
  }
}

bool ModelEffect::material(double length_m) const {
  const EffectInfo& info = effectInfo(kind);
  bool decides = false;
  for (std::size_t k = 0; k < info.parameters.size() && k < values.size(); ++k) {
    const EffectParameter& p = info.parameters[k];
    if (p.negligible <= 0.0) continue;
    decides = true;
    const double neutral = p.neutral * (p.depthFraction ? length_m : 1.0);
    if (std::fabs(values[k] - neutral) > p.negligible) return true;
  }
  return !decides;
}

bool ModelEffects::has(EffectKind kind) const {
  return std::any_of(m_effects.begin(), m_effects.end(), [kind](const ModelEffect& e) { return e.kind == kind; });
}

double ModelEffects::signalLag_s() const {
  double tau = 0.0;
  for (const ModelEffect& e : m_effects)
    if (e.kind == EffectKind::SignalLag) tau += e.values.at(0);
  return tau;
}

PileModel ModelEffects::pile(const PileModel& nominal) const {
  PileModel pile = nominal;
  for (const ModelEffect& e : m_effects) {
    if (e.kind != EffectKind::ImpedanceChange) continue;
    const double x = e.values.at(0);
    const double ratio = e.values.at(1);
    // Split the segment list at x and scale the area below it: EA/c scales with A at the same material.
    std::vector<PileSegment> out;
    double top = 0.0;
    for (PileSegment s : pile.segments()) {
      const double bottom = top + s.length_m;
      if (bottom <= x) {
        out.push_back(s);
      } else if (top >= x) {
        s.area_m2 *= ratio;
        out.push_back(s);
      } else {
        PileSegment upper = s;
        upper.length_m = x - top;
        PileSegment lower = s;
        lower.length_m = bottom - x;
        lower.area_m2 *= ratio;
        out.push_back(upper);
        out.push_back(lower);
      }
      top = bottom;
    }
    const PileModel before = pile;
    pile = PileModel(out);
    pile.copyAttachments(before);
  }
  for (const ModelEffect& e : m_effects)
    if (e.kind == EffectKind::Plug) {
      PilePlug plug = pile.plug();
      plug.mass_kg += e.values.at(0);
      plug.damping_Nspm += e.values.at(1);
      pile.setPlug(plug);
    }
  return pile;
}

bool ModelEffects::changesPile() const { return has(EffectKind::ImpedanceChange) || has(EffectKind::Plug); }

bool ModelEffects::changesSoil() const {
  return std::any_of(m_effects.begin(), m_effects.end(), [](const ModelEffect& e) {
    return e.kind != EffectKind::SignalLag && e.kind != EffectKind::ImpedanceChange && e.kind != EffectKind::Plug;
  });
}

bool ModelEffects::changesStatics() const {
  return std::any_of(m_effects.begin(), m_effects.end(), [](const ModelEffect& e) {
    return e.kind == EffectKind::Hardening || e.kind == EffectKind::ToeGap || e.kind == EffectKind::ResidualForce ||
           e.kind == EffectKind::ImpedanceChange;
  });
}

void applyEffect(const ModelEffect& e, const EffectLawContext& c, ExtendedSoilParams& p) {
  switch (e.kind) {
    case EffectKind::DampingDrop:
      p.dampingRatioAfterPeak = e.values.at(0);
      break;
    case EffectKind::UnloadingQuake:
      p.unloadingFactor = e.values.at(0);
      break;
    case EffectKind::Hardening:
      p.hardening = e.values.at(0);
      break;
    case EffectKind::ToeGap:
      if (p.toe) p.gap_m = e.values.at(0);
      break;
    case EffectKind::SmithDamping:
      p.smith = true;
      break;
    case EffectKind::RadiationDamping:
      if (!p.toe && c.pileMass_kg > 0.0 && c.supportRate_ps > 0.0) {
        p.soilMass_kg = e.values.at(0) * c.pileMass_kg;
        p.supportDamping_Nspm = e.values.at(1) * c.pileMass_kg * c.supportRate_ps;
      }
      break;
    case EffectKind::ResidualForce: {
      const double locked = e.values.at(0) * c.toeUltimate_N;
      if (p.toe) {
        p.initialForce_N = std::min(locked, p.ultimate_N);
      } else if (c.skinUltimate_N > 0.0) {
        p.initialForce_N = -std::min(locked * p.ultimate_N / c.skinUltimate_N, p.ultimate_N);
      }
      break;
    }
    case EffectKind::SignalLag:
    case EffectKind::ImpedanceChange:
    case EffectKind::Plug:  // on the pile (ModelEffects::pile)
      break;
  }
}

ExtendedSoilParams ModelEffects::lawParameters(const SoilParameters& mesh, int i, double pileMass_kg,
                                               double supportRate_ps) const {
  const int n = mesh.size();
  ExtendedSoilParams p;
  p.ultimate_N = mesh.ultimate_N(i);
  p.quake_m = mesh.quake_m(i);
  p.damping_Nspm = mesh.damping_Nspm(i);
  p.toe = (i == n - 1);
  const EffectLawContext context{pileMass_kg, supportRate_ps, mesh.ultimate_N(n - 1),
                                 mesh.ultimate_N.head(n - 1).sum()};
  for (const ModelEffect& e : m_effects) applyEffect(e, context, p);
  return p;
}

SoilModel ModelEffects::soilModel(const SoilParameters& mesh, const LumpedPile& pile,
                                  const Eigen::VectorXd& lockedIn_N) const {
  mesh.validate();
  if (pile.size() != mesh.size()) throw std::invalid_argument("soil and pile mesh differ in size");
  if (lockedIn_N.size() != 0 && lockedIn_N.size() != mesh.size())
    throw std::invalid_argument("locked-in forces and pile mesh differ in size");
  const double L = pile.depth_m(pile.size() - 1);
  const double rate = L > 0.0 ? pile.waveSpeed(0) / L : 0.0;  // c/L
  SoilModel model(mesh.size());
  for (int i = 0; i < mesh.size(); ++i) {
    if (mesh.ultimate_N(i) <= 0.0 && mesh.damping_Nspm(i) <= 0.0) continue;
    ExtendedSoilParams p = lawParameters(mesh, i, pile.mass(i), rate);
    if (lockedIn_N.size() != 0) p.lockIn(p.initialForce_N + lockedIn_N(i));
    model.set(i, std::make_unique<ExtendedSoilLaw>(p));
  }
  return model;
}

std::string ModelEffects::describe() const {
  if (m_effects.empty()) return "none";
  std::ostringstream s;
  for (std::size_t k = 0; k < m_effects.size(); ++k) {
    const EffectInfo& info = effectInfo(m_effects[k].kind);
    s << (k ? " + " : "") << info.name << "(";
    for (std::size_t j = 0; j < info.parameters.size(); ++j)
      s << (j ? ", " : "") << info.parameters[j].name << " = "
        << formatEffectValue(m_effects[k].values.at(j), info.parameters[j]);
    s << ")";
  }
  return s.str();
}

}  // namespace dm
