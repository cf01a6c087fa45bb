#include "pile/PileModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dm {

double LumpedPile::criticalTimeStep() const {
  double best = elementLength_m / waveSpeed.maxCoeff();
  // Element-wise sqrt(M/k) bounds the step too when segments differ (A1.12 b); the half top and toe
  // elements are left out, as phi is defined on full elements (A1.13).
  for (int i = 1; i + 2 < size(); ++i) {
    best = std::min(best, std::sqrt(std::min(mass(i), mass(i + 1)) / stiffness(i)));
  }
  return best;
}

PileModel::PileModel(std::vector<PileSegment> segments) : m_segments(std::move(segments)) {
  if (m_segments.empty()) throw std::invalid_argument("pile model needs at least one segment");
  for (const auto& s : m_segments) s.validate();
}

PileModel PileModel::uniform(double length_m, double area_m2, double modulus_Pa, double density_kgpm3) {
  return PileModel({PileSegment{length_m, area_m2, modulus_Pa, density_kgpm3}});
}

double PileModel::length() const {
  double sum = 0.0;
  for (const auto& s : m_segments) sum += s.length_m;
  return sum;
}

double PileModel::waveSpeedAtTop() const {
  if (empty()) throw std::invalid_argument("empty pile model");
  return m_segments.front().waveSpeed();
}

double PileModel::impedanceAtTop() const {
  if (empty()) throw std::invalid_argument("empty pile model");
  return m_segments.front().impedance();
}

double PileModel::travelTime() const {
  double sum = 0.0;
  for (const auto& s : m_segments) sum += s.length_m / s.waveSpeed();
  return sum;
}

double PileModel::mass() const {
  double sum = 0.0;
  for (const auto& s : m_segments) sum += s.length_m * s.area_m2 * s.density_kgpm3;
  return sum;
}

const PileSegment& PileModel::segmentAt(double depth_m) const {
  if (empty()) throw std::invalid_argument("empty pile model");
  double top = 0.0;
  for (const auto& s : m_segments) {
    if (depth_m < top + s.length_m) return s;
    top += s.length_m;
  }
  return m_segments.back();
}

namespace {
// Integrate f(segment) * dx over [a, b] for a piecewise-constant property.
template <typename F>
double integrate(const std::vector<PileSegment>& segs, double a, double b, F f) {
  double sum = 0.0;
  double top = 0.0;
  for (const auto& s : segs) {
    const double lo = std::max(a, top);
    const double hi = std::min(b, top + s.length_m);
    if (hi > lo) sum += f(s) * (hi - lo);
    top += s.length_m;
  }
  // Floating round-off at the very bottom: attribute any remainder to the last segment.
  if (b > top && !segs.empty()) sum += f(segs.back()) * (b - std::max(a, top));
  return sum;
}
}  // namespace

LumpedPile PileModel::discretize(int n) const {
  if (empty()) throw std::invalid_argument("cannot discretize an empty pile model");
  if (n < 2 || n > 2000)
    throw std::invalid_argument("number of pile elements must be in [2, 2000], got " + std::to_string(n));
  // The gauges are at the middle of the top element (App. A1), so only its lower half lies below them;
  // the toe mass is likewise the upper half of an element centred on the toe. Masses sit at i dL,
  // dL = L / (n - 1), and the n - 1 springs span exactly L. (With full toe element, dL = L / (n - 1/2), the
  // springs spanned L - dL/2: the static stiffness came out up to 4 % high at n = 10 and the toe
  // reflection arrived dL/(2c) early.)
  const double L = length();
  const double dx = L / (n - 1);
  LumpedPile p;
  p.elementLength_m = dx;
  p.mass.resize(n);
  p.stiffness.resize(n - 1);
  p.impedance.resize(n);
  p.waveSpeed.resize(n);
  p.depth_m.resize(n);
  for (int i = 0; i < n; ++i) {
    const double a = i == 0 ? 0.0 : (i - 0.5) * dx;
    const double b = std::min((i + 0.5) * dx, L);
    p.mass(i) =
        integrate(m_segments, a, b, [](const PileSegment& s) { return s.area_m2 * s.density_kgpm3; });  // (A1.2)
    const PileSegment& mid = segmentAt(i * dx);
    p.impedance(i) = mid.impedance();
    p.waveSpeed(i) = mid.waveSpeed();
    p.depth_m(i) = std::min(b, L);
  }
  for (int i = 0; i + 1 < n; ++i) {
    const double flexibility = integrate(m_segments, i * dx, (i + 1) * dx,
                                         [](const PileSegment& s) { return 1.0 / (s.modulus_Pa * s.area_m2); });
    p.stiffness(i) = 1.0 / flexibility;  // (A1.1) for a uniform pile: EA / dL
  }
  p.plug = m_plug;
  for (const PileSplice& s : m_splices) {  // the spring spanning the splice's depth
    const int spring = std::clamp(static_cast<int>(std::floor(s.depth_m / dx)), 0, n - 2);
    p.splices.push_back({spring, s.slack_m, s.tensionLimit_N});
  }
  for (int i = 0; !m_crackZones.empty() && i + 1 < n; ++i) {
    // The spring's tension flexibility with E_t = r E inside the zones (in series, as the stiffness above); a
    // splice's spring keeps the joint's law (PileSplice), which already governs its tension.
    const bool splice =
        std::any_of(p.splices.begin(), p.splices.end(), [i](const SpliceJoint& j) { return j.index == i; });
    double softer = 0.0;  // the flexibility the zones add in tension
    for (const PileCrackZone& z : m_crackZones) {
      const double lo = std::max(z.top_m, i * dx), hi = std::min(z.bottom_m, (i + 1) * dx);
      if (hi <= lo) continue;
      softer += (1.0 / z.tensionRatio - 1.0) *
                integrate(m_segments, lo, hi, [](const PileSegment& s) { return 1.0 / (s.modulus_Pa * s.area_m2); });
    }
    if (softer <= 0.0 || splice) continue;
    const double flexibility = 1.0 / p.stiffness(i);
    p.cracked.push_back({i, flexibility / (flexibility + softer)});
  }
  return p;
}

void PileModel::setPlug(const PilePlug& plug) {
  plug.validate();
  m_plug = plug;
}

void PileModel::setSplices(std::vector<PileSplice> splices) {
  for (const PileSplice& s : splices) s.validate(length());
  m_splices = std::move(splices);
}

void PileModel::setCrackZones(std::vector<PileCrackZone> zones) {
  for (const PileCrackZone& z : zones) z.validate(length());
  std::sort(zones.begin(), zones.end(),
            [](const PileCrackZone& a, const PileCrackZone& b) { return a.top_m < b.top_m; });
  for (std::size_t k = 1; k < zones.size(); ++k)
    if (zones[k].top_m < zones[k - 1].bottom_m)
      throw std::invalid_argument("crack zones overlap: " + std::to_string(zones[k - 1].top_m) + " to " +
                                  std::to_string(zones[k - 1].bottom_m) + " m and " + std::to_string(zones[k].top_m) +
                                  " to " + std::to_string(zones[k].bottom_m) + " m");
  m_crackZones = std::move(zones);
}

void PileModel::copyAttachments(const PileModel& other) {
  setPlug(other.m_plug);
  setSplices(other.m_splices);
  setCrackZones(other.m_crackZones);
}

bool PileModel::samePileAs(const PileModel& other) const {
  if (m_segments.size() != other.m_segments.size()) return false;
  const auto close = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y)); };
  for (std::size_t k = 0; k < m_segments.size(); ++k) {
    const PileSegment& s = m_segments[k];
    const PileSegment& t = other.m_segments[k];
    if (!close(s.length_m, t.length_m) || !close(s.area_m2, t.area_m2) || !close(s.modulus_Pa, t.modulus_Pa) ||
        !close(s.density_kgpm3, t.density_kgpm3))
      return false;
  }
  return true;
}

}  // namespace dm
