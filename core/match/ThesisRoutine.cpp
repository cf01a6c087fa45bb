#include "match/ThesisRoutine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "delta/DeltaCurves.h"
#include "simplified/SimplifiedMethods.h"
#include "simplified/WaveEstimates.h"
#include "solver/FreePile.h"

namespace dm {

void ThesisRoutineParams::validate() const {
  if (!(quakeCap_m > 0.0)) throw std::invalid_argument("quake cap must be > 0");
  if (maxCycles < 1 || maxCycles > 50) throw std::invalid_argument("maxCycles must be in [1, 50]");
  if (!(smoothing_Lc >= 0.0) || smoothing_Lc > 1.0) throw std::invalid_argument("smoothing_Lc must be in [0, 1]");
}

namespace {

// Centred moving average over w samples ("time averaging", App. A3.7).
Eigen::VectorXd smooth(const Eigen::VectorXd& y, int w) {
  if (w <= 1) return y;
  const int h = w / 2;
  const Eigen::Index n = y.size();
  Eigen::VectorXd out(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index a = std::max<Eigen::Index>(0, k - h);
    const Eigen::Index b = std::min<Eigen::Index>(n - 1, k + h);
    out(k) = y.segment(a, b - a + 1).mean();
  }
  return out;
}

// One damping distribution being iterated.
struct Trial {
  SoilParameters soil;
  double targetDamping = 0.0;  // max D wanted (sum of element maxima)
  MatchQuality quality;
  Eigen::VectorXd errorDelta;
  double score = 1e300;
  double actualDamping = 0.0;  // max D of the analysis that gave quality
};

class Routine {
 public:
  Routine(const ForwardModel& m, const ThesisRoutineParams& p, const Progress* progress)
      : m_m(m), m_p(p), m_progress(progress), m_w(m.windows()), m_n(m.elements()) {
    const BlowSignals& b = m.blow();
    m_lc = b.travelTime_s;
    m_z = b.impedance_Nspm;
    m_t = m.time();
    const double dtS = b.sampleInterval();
    m_smooth = std::max(1, static_cast<int>(std::lround(p.smoothing_Lc * m_lc / dtS)));
  }

  ThesisResult run() {
    ThesisResult res;
    initialPrediction();
    // Distribution 1: all damping at the toe.
    Trial d1 = m_initial;
    iterate(d1, 1);
    res.distributions[0] = toSolution(d1, "thesis: toe damping");
    if (cancelled()) return finish(res, d1);
    // Distributions 2 and 3 start from the velocities and matrices of the best distribution-1 match.
    const SolverResult base = analyse(d1.soil);
    Trial d2 = skinDamping(d1, base, false);
    iterate(d2, 2);
    res.distributions[1] = toSolution(d2, "thesis: uniform skin damping");
    if (cancelled()) return finish(res, d1);
    Trial d3 = skinDamping(d1, base, true);
    iterate(d3, 3);
    res.distributions[2] = toSolution(d3, "thesis: one skin damper and toe");
    if (cancelled()) return finish(res, d1);
    combine(res, {&d1, &d2, &d3});
    return res;
  }

  //! The initial prediction alone (A3.58-A3.67), no analysis.
  ThesisResult initialOnly() {
    ThesisResult res;
    initialPrediction();
    record(res);
    return res;
  }

  int analyses() const { return m_analyses; }
  std::string log() const { return m_log.str(); }
  //! The initial prediction's curves, the windows and the cycle history into \p res.
  void record(ThesisResult& res) {
    res.t = m_t;
    res.measuredDelta = m_delta;
    res.reducedDelta = m_reduced;
    res.windows = m_w;
    res.cycles = std::move(m_cycles);
  }

 private:
  bool cancelled() const { return m_progress && m_progress->cancelled(); }

  double vA(double t) const { return t < 0.0 ? 0.0 : interpolateSignal(m_t, m_m.measuredVelocity(), t, true); }
  double uA(double t) const {
    const BlowSignals& b = m_m.blow();
    if (t < 0.0) return 0.0;
    return interpolateSignal(b.t, b.displacement, t, false) - interpolateSignal(b.t, b.displacement, 0.0, false);
  }
  double at(const Eigen::VectorXd& y, double t) const { return interpolateSignal(m_t, y, t, false); }
  double xi(int i) const { return m_lc * static_cast<double>(i) / m_n; }  // x_i / c, thesis element i = 1..n

  SolverResult analyse(const SoilParameters& soil) {
    ++m_analyses;
    return m_m.simulate(m_m.soilModel(soil));
  }

  // Initial prediction (A3.58-A3.67) with the Measured Delta smoothed and its early part zeroed (A3.7).
  void initialPrediction() {
    const BlowSignals& b = m_m.blow();
    MeasuredDelta md = measuredDelta(b);
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(m_t.size());
    for (Eigen::Index k = 0; k < m_t.size(); ++k) delta(k) = interpolateSignal(md.t, md.delta, m_t(k), false);
    delta = smooth(delta, m_smooth);
    // Zero the early Delta curve until it starts definitely to increase (A3.7): before the last time
    // ahead of t_m + 2L/c at which it was below 2% of its peak.
    const double peak = delta.maxCoeff();
    double tz = 0.0;
    for (Eigen::Index k = 0; k < m_t.size() && m_t(k) < m_w.ti(m_n); ++k)
      if (delta(k) < 0.02 * peak) tz = m_t(k);
    for (Eigen::Index k = 0; k < m_t.size() && m_t(k) <= tz; ++k) delta(k) = 0.0;
    m_delta = delta;

    // Phase III for total shear and max damping (App. D), on the processed curve.
    const double deltaN = at(delta, m_w.ti(m_n));
    MeasuredDelta processed = md;
    for (Eigen::Index k = 0; k < md.t.size(); ++k) processed.delta(k) = interpolateSignal(m_t, delta, md.t(k), false);
    const PhaseIIIResult p3 = phaseIII(b, processed);
    m_shear = p3.valid ? std::max(0.0, p3.shear_N) : 0.5 * deltaN;
    m_maxD = p3.valid ? std::max(0.0, p3.maxDamping_N) : 0.0;
    ThesisInitialInput in;
    in.t = m_t;
    in.delta = delta;
    in.windows = m_w;
    in.impedance_Nspm = m_z;
    in.shear_N = m_shear;
    in.maxDamping_N = m_maxD;
    in.quakeCap_m = m_p.quakeCap_m;
    in.topVelocity_mps = [this](double t) { return vA(t); };
    in.topDisplacement_m = [this](double t) { return uA(t); };
    const ThesisInitialPrediction ip = thesisInitialPrediction(in);
    m_vToe = ip.toeVelocity_mps;
    m_reduced = ip.reducedDelta;
    const double qToe = ip.toeQuake_m;
    Trial tr;
    tr.soil = ip.soil;
    tr.targetDamping = m_maxD;
    m_initial = tr;
    m_log << "initial: Phase III shear " << m_shear << " N, max D " << m_maxD << " N, toe quake " << qToe << " m, d_n "
          << tr.soil.damping_Nspm(m_n - 1) << " N s/m\n";
  }

  // C (A3.68) and E (A3.70) matrices from an analysis, rows j and columns i (thesis elements 1..n, 0-based).
  void influence(const SolverResult& r, const SoilParameters& soil, Eigen::MatrixXd& C, Eigen::MatrixXd& E) const {
    ThesisInfluenceInput in;
    in.windows = m_w;
    in.quake_m = soil.quake_m;
    in.maxVelocity_mps.resize(m_n);
    for (int i = 0; i < m_n; ++i) in.maxVelocity_mps(i) = r.v.row(m_m.representativeMass(i)).maxCoeff();
    in.displacement_m = [&](int e, double t) { return m_m.historyAt(r.u, m_m.representativeMass(e), t, r.dt); };
    in.velocity_mps = [&](int e, double t) { return m_m.historyAt(r.v, m_m.representativeMass(e), t, r.dt); };
    ThesisInfluence m = thesisInfluenceMatrices(in);
    C = std::move(m.C);
    E = std::move(m.E);
  }

  double totalMaxDamping(const SolverResult& r) const {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < r.dampingSoil.rows(); ++i) sum += r.dampingSoil.row(i).cwiseAbs().maxCoeff();
    return sum;
  }

  static double score(const MatchQuality& q) {
    return std::fabs(q.e1) / q.cr1 + std::fabs(q.e2) / q.cr2 + std::fabs(q.e3) / q.cr3;
  }

  // The iteration of one distribution (A3.68-A3.76); keeps the best cycle.
  void iterate(Trial& tr, int distribution) {
    Trial best = tr;
    double lastE1 = std::numeric_limits<double>::infinity();
    bool e1Stalled = false;
    for (int cycle = 1; cycle <= m_p.maxCycles; ++cycle) {
      if (cancelled()) break;
      const SolverResult r = analyse(tr.soil);
      const Eigen::VectorXd fc = m_m.computedForce(r);
      tr.errorDelta = smooth(m_m.measuredForce() - fc, m_smooth);
      tr.quality = evaluateMatch(m_t, m_m.measuredForce(), fc, m_m.windowsFor(r));
      tr.score = score(tr.quality);
      tr.actualDamping = totalMaxDamping(r);
      post(tr, distribution, cycle);
      m_log << "  d" << distribution << " cycle " << cycle << ": E1 " << tr.quality.e1 << " E2 " << tr.quality.e2
            << " E3 " << tr.quality.e3 << " shear " << tr.soil.totalUltimate() << " toe " << tr.soil.ultimate_N(m_n - 1)
            << "\n";
      if (tr.score < best.score) best = tr;
      // The A3.7 example goes on exchanging damping and shear by E3 while |E3| < CR3 (E3 = 26 kip there);
      // the distribution is accepted once E3 is also within half its limit.
      if (tr.quality.criteriaMet() && std::fabs(tr.quality.e3) <= 0.5 * tr.quality.cr3) break;
      // The skin correction is repeated while it reduces |E1|; once it no longer does ("the Delta curve
      // portion ... for 2L/c after impact cannot be reduced to small values", A3.7), E1 is left as it is
      // and the toe (E2) and the damping/shear exchange (E3, A3.76) are corrected from there.
      if (std::fabs(tr.quality.e1) > tr.quality.cr1 && !e1Stalled && std::fabs(tr.quality.e1) >= 0.9 * lastE1) {
        e1Stalled = true;
        if (best.score < tr.score) tr = best;  // continue from the best skin distribution
      }
      lastE1 = std::fabs(tr.quality.e1);
      ThesisCorrectionInput ci;
      ci.quality = tr.quality;
      ci.e1Stalled = e1Stalled;
      ci.actualDamping_N = tr.actualDamping;
      if (thesisCorrectionKind(tr.quality, e1Stalled) == ThesisCorrectionKind::SkinShear) {
        // Skin and toe shear from the reduced Error Delta curve; the E matrix from this cycle's analysis.
        Eigen::MatrixXd C, E;
        influence(r, tr.soil, C, E);
        ci.toeInfluence = E.col(m_n - 1);
        ci.errorDeltaAtT_N.resize(m_n);
        for (int j = 0; j < m_n; ++j) ci.errorDeltaAtT_N(j) = at(tr.errorDelta, m_w.ti(j + 1));
      }
      thesisCorrectionCycle(tr.soil, tr.targetDamping, ci);
    }
    if (!best.errorDelta.size()) best = tr;
    tr = best;
    m_log << "distribution " << distribution << ": E1 " << tr.quality.e1 << ", E2 " << tr.quality.e2 << ", E3 "
          << tr.quality.e3 << " N, shear " << tr.soil.totalUltimate() << " N\n";
  }

  // Distributions 2 and 3 (A3.77-A3.81): skin dampers from the E matrix of the best toe-damping match.
  Trial skinDamping(const Trial& d1, const SolverResult& base, bool single) {
    Eigen::MatrixXd C, E;
    influence(base, d1.soil, C, E);
    const double maxDImp = d1.targetDamping;
    std::vector<double> dmax(static_cast<std::size_t>(m_n), 0.0);
    if (!single) {
      for (int e = 1; e < m_n - 1; ++e) dmax[static_cast<std::size_t>(e)] = maxDImp / (2.0 * (m_n - 2));  // (A3.77)
      // (A3.78), (A3.79): the skin dampers must not exceed the Measured Delta curve before 2L/c.
      for (int j = 1; j < m_n - 1; ++j) {
        double others = 0.0;
        for (int i = 1; i < m_n - 1; ++i)
          if (i != j) others += dmax[static_cast<std::size_t>(i)] * E(j, i);
        const double allowed = at(m_delta, m_w.ti(j + 1)) - others;
        dmax[static_cast<std::size_t>(j)] = std::clamp(allowed, 0.0, dmax[static_cast<std::size_t>(j)]);
      }
    } else {
      // One damper at the largest skin shear of the upper half (A3.7, third distribution).
      int best = 1;
      for (int e = 1; e < m_n / 2; ++e)
        if (d1.soil.ultimate_N(e) > d1.soil.ultimate_N(best)) best = e;
      dmax[static_cast<std::size_t>(best)] = std::min(0.5 * maxDImp, d1.soil.ultimate_N(best));
    }
    // (A3.80): the total damping force at its peak is 2 sum(skin first-arrival maxima) + toe.
    double skin = 0.0;
    for (int e = 1; e < m_n - 1; ++e) skin += dmax[static_cast<std::size_t>(e)];
    if (2.0 * skin > maxDImp && skin > 0.0)
      for (double& v : dmax) v *= maxDImp / (2.0 * skin);
    skin = std::min(skin, 0.5 * maxDImp);
    dmax[static_cast<std::size_t>(m_n - 1)] = std::max(0.0, maxDImp - 2.0 * skin);

    Trial tr;
    tr.soil = d1.soil;
    tr.targetDamping = maxDImp;
    for (int e = 1; e < m_n; ++e) {
      // d_i from the first-arrival velocity maxima of the previous match (A3.80 text).
      const int mass = m_m.representativeMass(e);
      double vmax = 0.0;
      const double tFirst = m_w.tm + xi(e + 1) + 0.25 * m_lc;
      for (Eigen::Index j = 0; j < base.v.cols(); ++j)
        if (m_m.analysisStart() + base.t(j) <= tFirst) vmax = std::max(vmax, base.v(mass, j));
      if (e == m_n - 1) vmax = std::max(vmax, m_vToe);
      tr.soil.damping_Nspm(e) = vmax > 0.0 ? dmax[static_cast<std::size_t>(e)] / vmax : 0.0;
    }
    // Shear from the Measured Delta reduced by all dampers and the toe reflection (A3.81).
    Eigen::VectorXd red = m_delta;
    std::vector<double> atTi(static_cast<std::size_t>(m_n) + 1, 0.0);
    for (int j = 1; j <= m_n; ++j) {
      double damp = 0.0;
      for (int i = 1; i < m_n; ++i) damp += E(j - 1, i) * dmax[static_cast<std::size_t>(i)];
      // c_{j,n} counts the toe's direct and reflected waves (2 at t_n); one S_o is the doubling to remove.
      atTi[static_cast<std::size_t>(j)] = at(m_delta, m_w.ti(j)) - damp - 0.5 * m_shear * C(j - 1, m_n - 1);
    }
    for (int e = 1; e < m_n; ++e)
      tr.soil.ultimate_N(e) = std::max(0.0, atTi[static_cast<std::size_t>(e) + 1] - atTi[static_cast<std::size_t>(e)]);
    const double avg = 0.5 * (tr.soil.ultimate_N(m_n - 1) + tr.soil.ultimate_N(m_n - 2));
    tr.soil.ultimate_N(m_n - 1) = avg;
    tr.soil.ultimate_N(m_n - 2) = avg;
    return tr;
  }

  // Least-squares combination of the three distributions (A3.82-A3.86) made non-negative (A3.87).
  void combine(ThesisResult& res, const std::vector<Trial*>& trials) {
    const MatchWindows& w = m_w;
    const double t2 = w.ti(2);
    const double tn = w.ti(m_n);
    const double tf = w.tf;
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3, 3);
    for (Eigen::Index k = 0; k < m_t.size(); ++k) {
      const double t = m_t(k);
      double wt = 0.0;  // (A3.86)
      if (t > t2 && t < tn) wt = 1.0;
      if (t >= tn && t < tf) wt = 1.0 - std::pow((t - tn) / (tf - tn), 2);
      if (wt <= 0.0) continue;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) G(a, b) += wt * trials[a]->errorDelta(k) * trials[b]->errorDelta(k);
    }
    G /= std::max(G.trace(), 1e-300);  // scale so that the KKT system is well conditioned
    // minimize a' G a subject to sum a = 1 (A3.83, A3.85): KKT system.
    Eigen::Matrix4d K = Eigen::Matrix4d::Zero();
    K.topLeftCorner(3, 3) = 2.0 * G + 1e-12 * G.trace() * Eigen::Matrix3d::Identity();
    K.block(0, 3, 3, 1).setOnes();
    K.block(3, 0, 1, 3).setOnes();
    Eigen::Vector4d rhs(0.0, 0.0, 0.0, 1.0);
    Eigen::Vector4d sol = K.fullPivLu().solve(rhs);
    Eigen::Vector3d a = sol.head<3>();
    if (!a.allFinite()) a = Eigen::Vector3d(1.0, 0.0, 0.0);
    // (A3.87): while a parameter is negative, move the most negative coefficient towards zero (keeping the
    // others' ratios) just far enough that no parameter is negative.
    auto params = [&](const Eigen::Vector3d& c) {
      SoilParameters p = SoilParameters::zeros(m_n);
      p.quake_m = trials[0]->soil.quake_m;
      for (int j = 0; j < 3; ++j) {
        p.ultimate_N += c(j) * trials[j]->soil.ultimate_N;
        p.damping_Nspm += c(j) * trials[j]->soil.damping_Nspm;
      }
      return p;
    };
    auto negative = [&](const SoilParameters& p) {
      return (p.ultimate_N.array() < -1e-9).any() || (p.damping_Nspm.array() < -1e-9).any();
    };
    for (int guard = 0; guard < 3 && negative(params(a)); ++guard) {
      int k = 0;
      a.minCoeff(&k);
      if (a(k) >= 0.0) break;
      const double others = 1.0 - a(k);
      double lo = a(k), hi = 0.0;  // bisect on a_k in [a_k, 0]
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        Eigen::Vector3d c = a;
        for (int j = 0; j < 3; ++j)
          if (j != k) c(j) = a(j) * (1.0 - mid) / others;
        c(k) = mid;
        if (negative(params(c)))
          lo = mid;
        else
          hi = mid;
      }
      Eigen::Vector3d c = a;
      for (int j = 0; j < 3; ++j)
        if (j != k) c(j) = a(j) * (1.0 - hi) / others;
      c(k) = hi;
      a = c;
    }
    SoilParameters pf = params(a);
    pf.ultimate_N = pf.ultimate_N.cwiseMax(0.0);
    pf.damping_Nspm = pf.damping_Nspm.cwiseMax(0.0);
    for (int j = 0; j < 3; ++j) res.combination[j] = a(j);
    Trial fin;
    fin.soil = pf;
    const SolverResult r = analyse(pf);
    const Eigen::VectorXd fc = m_m.computedForce(r);
    fin.errorDelta = m_m.measuredForce() - fc;
    fin.quality = evaluateMatch(m_t, m_m.measuredForce(), fc, m_m.windowsFor(r));
    fin.score = score(fin.quality);
    post(fin, 4, 1);
    // The combination assumes the Error Delta curves superpose (A3.84); the soil is nonlinear, so when the
    // combined parameters match worse than the best single distribution, that distribution is reported.
    const Trial* bestSingle = trials[0];
    for (const Trial* t : trials)
      if (t->quality.quality < bestSingle->quality.quality) bestSingle = t;
    const Trial& chosen = fin.quality.quality <= bestSingle->quality.quality ? fin : *bestSingle;
    m_log << "combination a = (" << a(0) << ", " << a(1) << ", " << a(2) << "), MQ " << fin.quality.quality
          << (&chosen == &fin ? " (used)\n" : " (worse than the best distribution, which is used)\n");
    res.solution = toSolution(chosen, "thesis routine");
  }

  ThesisResult& finish(ThesisResult& res, const Trial& fallback) {
    res.solution = toSolution(fallback, "thesis routine");
    res.cancelled = true;
    return res;
  }

  Solution toSolution(const Trial& tr, const std::string& name) {
    Solution s;
    s.name = name;
    s.method = "thesis";
    s.soil = tr.soil;
    s.precompression_N = m_m.blow().precompression_N;
    const SolverResult r = analyse(tr.soil);
    s.quality = m_m.quality(r);
    s.maxDamping_N = totalMaxDamping(r);
    s.capacityRange_N = {s.capacity(), s.capacity()};
    s.toeRange_N = {s.toe(), s.toe()};
    s.shaftRange_N = {s.shaft(), s.shaft()};
    s.iterations = m_analyses;
    return s;
  }

  void post(const Trial& tr, int distribution, int cycle) {
    m_cycles.push_back(ThesisSnapshot{distribution, cycle, tr.soil, m_t, tr.errorDelta, tr.quality});
    if (!m_progress) return;
    m_progress->post(m_cycles.back());
    m_progress->notify(std::min(1.0, (distribution - 1 + cycle / static_cast<double>(m_p.maxCycles)) / 4.0),
                       "thesis routine");
  }

  const ForwardModel& m_m;
  const ThesisRoutineParams& m_p;
  const Progress* m_progress;
  const MatchWindows& m_w;
  int m_n;
  double m_lc = 0.0, m_z = 0.0, m_shear = 0.0, m_maxD = 0.0, m_vToe = 0.0;
  int m_smooth = 1;
  Eigen::VectorXd m_t, m_delta, m_reduced;
  std::vector<ThesisSnapshot> m_cycles;
  Trial m_initial;
  int m_analyses = 0;
  std::ostringstream m_log;
};

}  // namespace

ThesisInitialPrediction thesisInitialPrediction(const ThesisInitialInput& in) {
  const MatchWindows& w = in.windows;
  const int n = w.elements;
  if (n < 3) throw std::invalid_argument("thesis initial prediction: at least 3 elements");
  if (in.t.size() < 2 || in.delta.size() != in.t.size())
    throw std::invalid_argument("thesis initial prediction: t and delta must have the same size (>= 2)");
  if (!in.topVelocity_mps || !in.topDisplacement_m)
    throw std::invalid_argument("thesis initial prediction: the top velocity and displacement are needed");
  auto at = [&](const Eigen::VectorXd& y, double t) { return interpolateSignal(in.t, y, t, false); };
  const auto& vA = in.topVelocity_mps;
  const auto& uA = in.topDisplacement_m;
  const double tm = w.tm;
  const double vmax = vA(tm);
  const double deltaN = at(in.delta, w.ti(n));
  ThesisInitialPrediction out;
  // Quakes (A3.58-A3.60), capped at 0.12 in.
  out.toeVelocity_mps = std::max(0.1 * vmax, maxToeVelocityA358(vmax, deltaN, in.impedance_Nspm));
  const double uTm = uA(tm);
  out.toeQuake_m = toeQuakeA359(uTm, out.toeVelocity_mps, vmax);
  SoilParameters& soil = out.soil;
  soil = SoilParameters::zeros(n);
  for (int e = 0; e < n; ++e) {
    const double x = static_cast<double>(e + 1) / n;                                        // x_i / L
    soil.quake_m(e) = std::clamp(uTm - (uTm - out.toeQuake_m) * x, 0.1e-3, in.quakeCap_m);  // (A3.60)
  }
  const double q1 = std::max(uTm, 1e-6);
  // Reduced Delta curve (A3.65) and the shear distribution (A3.66).
  Eigen::VectorXd red(in.t.size());
  for (Eigen::Index k = 0; k < in.t.size(); ++k) {
    const double s = in.t(k) - 2.0 * w.travelTime;
    const double uStar = s < tm ? uA(s) : q1;
    red(k) = in.delta(k) - 2.0 * in.maxDamping_N * vA(s) / vmax - in.shear_N * std::min(uStar / q1, 1.0);
  }
  out.reducedDelta = red;
  // S_{0,i} = Delta_red(t_i) - Delta_red(t_{i-1}) (A3.66) for thesis elements 2..n; the top element carries
  // no soil (A3.6); the last two are averaged (A3.7 example); negative values are not allowed.
  for (int e = 1; e < n; ++e) soil.ultimate_N(e) = std::max(0.0, at(red, w.ti(e + 1)) - at(red, w.ti(e)));
  const double avg = 0.5 * (soil.ultimate_N(n - 1) + soil.ultimate_N(n - 2));
  soil.ultimate_N(n - 1) = avg;
  soil.ultimate_N(n - 2) = avg;
  soil.ultimate_N(0) = 0.0;
  // Safeguard (not in the thesis): when t_m is late against 2L/c the reduced curve keeps reflection
  // effects (the thesis notes the scheme "will not apply" then); the distribution keeps its shape but
  // its total is set to the Phase III shear.
  const double sum = soil.totalUltimate();
  if (sum > 0.0 && in.shear_N > 0.0) soil.ultimate_N *= in.shear_N / sum;
  soil.damping_Nspm(n - 1) = toeDampingA367(in.maxDamping_N, out.toeVelocity_mps);  // (A3.67)
  return out;
}

ThesisInfluence thesisInfluenceMatrices(const ThesisInfluenceInput& in) {
  const MatchWindows& w = in.windows;
  const int n = w.elements;
  if (n < 1 || in.quake_m.size() != n || in.maxVelocity_mps.size() != n)
    throw std::invalid_argument("thesis influence matrices: quakes and maximum velocities must have n entries");
  if (!in.displacement_m || !in.velocity_mps)
    throw std::invalid_argument("thesis influence matrices: the element histories are needed");
  ThesisInfluence m;
  m.C.setZero(n, n);
  m.E.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    const double q = std::max(in.quake_m(i), 1e-6);
    const double vmax = std::max(in.maxVelocity_mps(i), 1e-9);
    const double x = w.travelTime * static_cast<double>(i + 1) / n;  // x_i / c
    for (int j = 0; j < n; ++j) {
      const double tj = w.ti(j + 1);
      const double t1 = tj - x;
      const double t2 = tj - (2.0 * w.travelTime - x);
      auto ustar = [&](double t) { return std::min(in.displacement_m(i, t), q); };
      m.C(j, i) = ustar(t1) / q + ustar(t2) / q;                             // (A3.68)
      m.E(j, i) = (in.velocity_mps(i, t1) + in.velocity_mps(i, t2)) / vmax;  // (A3.70)
    }
  }
  return m;
}

ThesisCorrectionKind thesisCorrectionKind(const MatchQuality& quality, bool e1Stalled) {
  if (std::fabs(quality.e1) > quality.cr1 && !e1Stalled) return ThesisCorrectionKind::SkinShear;
  if (std::fabs(quality.e2) > quality.cr2) return ThesisCorrectionKind::ToeShear;
  return ThesisCorrectionKind::DampingExchange;
}

Eigen::VectorXd thesisShearCorrection(const Eigen::VectorXd& errorDeltaAtT_N, const Eigen::VectorXd& toeInfluence,
                                      double dampingDeficit_N) {
  const Eigen::Index n = errorDeltaAtT_N.size();
  if (n < 3 || toeInfluence.size() != n)
    throw std::invalid_argument("thesis shear correction: n >= 3 values at t_j and n toe influences");
  Eigen::VectorXd corr = Eigen::VectorXd::Zero(n);
  for (Eigen::Index e = 1; e < n; ++e) {
    const double a1 = errorDeltaAtT_N(e) - toeInfluence(e) * dampingDeficit_N;  // (A3.72)
    const double a0 = errorDeltaAtT_N(e - 1) - toeInfluence(e - 1) * dampingDeficit_N;
    corr(e) = a1 - a0;  // (A3.73)
  }
  const double avg = 0.5 * (corr(n - 1) + corr(n - 2));
  corr(n - 1) = avg;
  corr(n - 2) = avg;
  return corr;
}

ThesisCorrectionKind thesisCorrectionCycle(SoilParameters& soil, double& targetDamping_N,
                                           const ThesisCorrectionInput& in) {
  const int n = soil.size();
  if (n < 3) throw std::invalid_argument("thesis correction: at least 3 elements");
  const MatchQuality& q = in.quality;
  const double actualD = in.actualDamping_N;
  const double ratio = actualD > 0.0 ? targetDamping_N / actualD : 1.0;
  const ThesisCorrectionKind kind = thesisCorrectionKind(q, in.e1Stalled);
  switch (kind) {
    case ThesisCorrectionKind::SkinShear: {
      if (in.errorDeltaAtT_N.size() != n) throw std::invalid_argument("thesis correction: Error Delta at n times");
      // Skin and toe shear from the reduced Error Delta curve (A3.72, A3.73); damping to its target.
      const Eigen::VectorXd corr =
          thesisShearCorrection(in.errorDeltaAtT_N, in.toeInfluence, targetDamping_N - actualD);
      for (int e = 1; e < n; ++e) soil.ultimate_N(e) = std::max(0.0, soil.ultimate_N(e) + corr(e));
      soil.damping_Nspm *= ratio;  // d corrected to produce the target max D (A3.7 example)
      break;
    }
    case ThesisCorrectionKind::ToeShear:
      // Toe shear adjusted by half of E2 (text after A3.75); damping kept at its target.
      soil.ultimate_N(n - 1) = std::max(0.0, soil.ultimate_N(n - 1) + 0.5 * q.e2);
      soil.damping_Nspm *= ratio;
      break;
    case ThesisCorrectionKind::DampingExchange: {
      // (A3.76): E3 > 0 means too little shear: subtract E3/2 of damping and add it as toe shear.
      targetDamping_N = std::max(0.0, targetDamping_N - 0.5 * q.e3);
      soil.ultimate_N(n - 1) = std::max(0.0, soil.ultimate_N(n - 1) + 0.5 * q.e3);
      const double r2 = actualD > 0.0 ? targetDamping_N / actualD : 1.0;
      soil.damping_Nspm *= r2;
      break;
    }
  }
  return kind;
}

ThesisRoutine::ThesisRoutine(const ForwardModel& model, ThesisRoutineParams params) : m_model(model), m_params(params) {
  m_params.validate();
}

ThesisResult ThesisRoutine::run(const Progress* progress) const {
  Routine r(m_model, m_params, progress);
  ThesisResult res = r.run();
  res.analyses = r.analyses();
  res.log = r.log();
  r.record(res);
  if (progress && progress->cancelled()) res.cancelled = true;
  return res;
}

ThesisResult ThesisRoutine::initialCurves() const { return Routine(m_model, m_params, nullptr).initialOnly(); }

}  // namespace dm
