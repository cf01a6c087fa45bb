#include "soil/ExtendedSoilLaw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "soil/ElastoPlasticLaw.h"

namespace dm {

namespace {
void require(bool ok, const char* message) {
  if (!ok) throw std::invalid_argument(message);
}
// Velocity below which the damping-drop peak is not tracked: the pile is at rest before impact.
constexpr double kRestVelocity_mps = 1e-3;
// The peak counts as passed once v is 10 % below it, so that the ringing of a stiff impact on the rise (a
// few per cent in a finely lumped pile) does not trigger the drop early.
constexpr double kPastPeak = 0.90;
}  // namespace

void ExtendedSoilParams::lockIn(double force_N) {
  initialForce_N = std::clamp(force_N, toe ? 0.0 : -ultimate_N, ultimate_N);
}

void ExtendedSoilParams::validate() const {
  ElastoPlasticParams{ultimate_N, quake_m, damping_Nspm, toe}.validate();
  require(std::isfinite(unloadingFactor) && unloadingFactor > 0.0 && unloadingFactor <= 1.0,
          "unloading_quake: C must be in (0, 1]");
  require(std::isfinite(hardening) && hardening >= 0.0, "hardening: h must be finite and >= 0");
  require(std::isfinite(gap_m) && gap_m >= 0.0, "toe_gap: g must be finite and >= 0");
  require(toe || gap_m == 0.0, "toe_gap: only the toe has a gap");
  require(std::isfinite(dampingRatioAfterPeak) && dampingRatioAfterPeak >= 0.0 && dampingRatioAfterPeak <= 1.0,
          "damping_drop: r must be in [0, 1]");
  require(std::isfinite(soilMass_kg) && soilMass_kg >= 0.0, "radiation_damping: soil mass must be >= 0");
  require(std::isfinite(supportDamping_Nspm) && supportDamping_Nspm >= 0.0,
          "radiation_damping: support damping must be >= 0");
  require(soilMass_kg == 0.0 || (supportDamping_Nspm > 0.0 && !toe),
          "radiation_damping: a skin soil mass needs a support damper > 0");
  require(std::isfinite(initialForce_N), "residual_force: the locked-in force must be finite");
  require(!toe || initialForce_N >= 0.0, "residual_force: the toe carries no locked-in tension");
  require(std::fabs(initialForce_N) <= ultimate_N * (1.0 + 1e-12),
          "residual_force: the locked-in force cannot exceed S0");
}

ExtendedSoilLaw::ExtendedSoilLaw(const ExtendedSoilParams& params) : m_params(params) {
  m_params.validate();
  m_k = m_params.ultimate_N > 0.0 ? m_params.ultimate_N / m_params.quake_m : 0.0;
  ExtendedSoilLaw::reset();
}

std::unique_ptr<ResistanceLaw> ExtendedSoilLaw::clone() const { return std::make_unique<ExtendedSoilLaw>(*this); }

void ExtendedSoilLaw::reset() {
  m_offset = m_k > 0.0 ? -m_params.initialForce_N / m_k : 0.0;
  m_yield = m_params.ultimate_N;
  m_virgin = true;
  m_wLast = 0.0;
  m_fLast = m_params.initialForce_N;
  m_touched = false;
  m_vPeak = 0.0;
  m_dropped = false;
  m_us = m_vs = m_tLast = 0.0;
  m_started = false;
}

inline ExtendedSoilLaw::Static ExtendedSoilLaw::staticAt(double w) const {
  Static s{0.0, m_offset, m_yield, false, m_virgin, 0.0};
  if (m_k <= 0.0) return s;
  // First unloading: the stiffer branch S0/(C q) starts from the committed force.
  const bool unloadingStarts = m_virgin && m_params.unloadingFactor < 1.0 && w < m_wLast && m_fLast > 0.0;
  const double kb = (m_virgin && !unloadingStarts) ? m_k : m_k / m_params.unloadingFactor;
  if (unloadingStarts) {
    s.offset = m_wLast - m_fLast / kb;
    s.virgin = false;
  }
  const double elastic = kb * (w - s.offset);
  if (elastic > m_yield) {  // (A3.30), with hardening beyond the quake
    const double slip = w - s.offset - m_yield / kb;
    s.force = m_yield + m_params.hardening * m_k * slip;
    s.yield = s.force;
    s.offset = w - s.force / kb;
    s.yielding = true;
    s.slope = m_params.hardening * m_k;
  } else if (!m_params.toe && elastic < -m_params.ultimate_N) {  // skin slips upwards (C.4)
    s.force = -m_params.ultimate_N;
    s.offset = w + m_params.ultimate_N / kb;
  } else if (m_params.toe && elastic < 0.0) {
    s.force = 0.0;  // the gap opens; the soil stays where it was (C.5)
  } else {
    s.force = elastic;
    s.slope = kb;
  }
  return s;
}

inline bool ExtendedSoilLaw::inContact(double w) const {
  if (!m_params.toe || m_params.gap_m <= 0.0) return true;
  return m_touched || w > 0.0;
}

inline double ExtendedSoilLaw::dampingFactor(double staticForce) const {
  double f = m_dropped ? m_params.dampingRatioAfterPeak : 1.0;
  if (m_params.smith) f *= m_params.ultimate_N > 0.0 ? std::fabs(staticForce) / m_params.ultimate_N : 0.0;
  return f;
}

inline ExtendedSoilLaw::Point ExtendedSoilLaw::pointAt(double u) const {
  Point p;
  p.w = springDisplacement(u);
  p.contact = inContact(p.w);
  if (p.contact) p.spring = staticAt(p.w);
  return p;
}

inline SoilForce ExtendedSoilLaw::forceAt(const Point& p, double v) const {
  SoilForce f;
  if (!p.contact) return f;  // toe gap still open: neither shear nor damping
  f.staticForce = p.spring.force - m_params.initialForce_N;
  f.dampingForce = m_params.damping_Nspm * dampingFactor(p.spring.force) * (v - m_vs);  // (A3.38)
  if (m_params.toe && f.dampingForce < 0.0) f.dampingForce = 0.0;
  return f;
}

SoilForce ExtendedSoilLaw::trial(double u, double v, double /*t*/) const { return forceAt(pointAt(u), v); }

double ExtendedSoilLaw::implicitVelocity(double impedance, double drive, double uBase, double h, double guess,
                                         Point* root) const {
  constexpr int kMaxSteps = 8;
  double v = guess;
  for (int step = 0; step < kMaxSteps; ++step) {
    // g(v) = impedance v + R(uBase + h v, v) - drive and its slope, R as forceAt() computes it.
    const Point p = pointAt(uBase + h * v);
    double g = impedance * v - drive;
    double slope = impedance;
    if (p.contact) {
      const Static& s = p.spring;
      const double factor = dampingFactor(s.force);
      const double relative = v - m_vs;
      double damping = m_params.damping_Nspm * factor * relative;
      double dampingSlope = m_params.damping_Nspm * factor;
      if (m_params.smith && m_params.ultimate_N > 0.0) {  // factor = r |S| / S0: d factor / dv = r sign(S) S' h / S0
        const double r = m_dropped ? m_params.dampingRatioAfterPeak : 1.0;
        dampingSlope +=
            m_params.damping_Nspm * r * std::copysign(1.0, s.force) * s.slope * h / m_params.ultimate_N * relative;
      }
      if (m_params.toe && damping < 0.0) {
        damping = 0.0;
        dampingSlope = 0.0;
      }
      g += s.force - m_params.initialForce_N + damping;
      slope += h * s.slope + dampingSlope;
    }
    if (g == 0.0 || std::fabs(g) <= 1e-12 * impedance * (std::fabs(v) + 1e-6)) {
      if (root) *root = p;
      return v;
    }
    if (!(slope >= impedance) || !std::isfinite(g)) break;  // not the monotone g the steps assume
    v -= g / slope;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double ExtendedSoilLaw::dampingTangent(double u, double v) const {
  const double w = springDisplacement(u);
  if (!inContact(w) || (m_params.toe && v <= 0.0)) return 0.0;
  return m_params.damping_Nspm * dampingFactor(staticAt(w).force);
}

void ExtendedSoilLaw::commit(double u, double v, double t) { commitAt(pointAt(u), v, t); }

SoilForce ExtendedSoilLaw::accept(double u, double v, double t, const Point* known) {
  // The point depends on the committed state only, which neither call below changes before using it.
  const Point p = known && known->w == springDisplacement(u) ? *known : pointAt(u);
  const SoilForce f = forceAt(p, v);
  commitAt(p, v, t);
  return f;
}

inline void ExtendedSoilLaw::commitAt(const Point& p, double v, double t) {
  const double dt = m_started ? t - m_tLast : 0.0;
  m_started = true;
  m_tLast = t;
  if (m_params.dampingRatioAfterPeak < 1.0 && !m_dropped) {
    if (v > m_vPeak)
      m_vPeak = v;
    else if (m_vPeak > kRestVelocity_mps && v < kPastPeak * m_vPeak)
      m_dropped = true;
  }
  if (!p.contact) {
    m_wLast = p.w;
    return;
  }
  if (m_params.toe && m_params.gap_m > 0.0) m_touched = true;
  const Static& s = p.spring;
  m_offset = s.offset;
  m_yield = s.yield;
  m_virgin = s.virgin;
  m_fLast = s.force;
  m_wLast = p.w;
  if (m_params.soilMass_kg > 0.0 && dt > 0.0) {
    // Soil mass: m_s a_s = R - c_s v_s, the support damper taken implicitly.
    const double r = s.force + m_params.damping_Nspm * dampingFactor(s.force) * (v - m_vs);
    const double m = m_params.soilMass_kg;
    m_vs = (m_vs + dt * r / m) / (1.0 + dt * m_params.supportDamping_Nspm / m);
    m_us += dt * m_vs;
  }
}

std::string ExtendedSoilLaw::describe() const {
  std::ostringstream s;
  s << (m_params.toe ? "toe" : "skin") << " S0=" << m_params.ultimate_N << " N q=" << m_params.quake_m
    << " m d=" << m_params.damping_Nspm << " N s/m";
  if (m_params.unloadingFactor != 1.0) s << " C=" << m_params.unloadingFactor;
  if (m_params.hardening != 0.0) s << " h=" << m_params.hardening;
  if (m_params.gap_m != 0.0) s << " gap=" << m_params.gap_m << " m";
  if (m_params.dampingRatioAfterPeak != 1.0) s << " r=" << m_params.dampingRatioAfterPeak;
  if (m_params.smith) s << " Smith";
  if (m_params.soilMass_kg != 0.0) s << " soil mass=" << m_params.soilMass_kg << " kg";
  if (m_params.initialForce_N != 0.0) s << " residual=" << m_params.initialForce_N << " N";
  return s.str();
}

}  // namespace dm
