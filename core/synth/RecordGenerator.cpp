#include "synth/RecordGenerator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rsa/RestStateSolver.h"
#include "soil/ElastoPlasticLaw.h"
#include "soil/ExtendedSoilLaw.h"
#include "synth/CharacteristicsPileRun.h"
#include "synth/CushionSpring.h"

namespace dm {

namespace {

//! Standard normal deviates from mt19937_64 via Box-Muller (portable, unlike std::normal_distribution).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : m_rng(seed) {}
  double next() {
    if (m_hasSpare) {
      m_hasSpare = false;
      return m_spare;
    }
    const double u1 = (static_cast<double>(m_rng() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(m_rng() >> 11) * 0x1.0p-53;          // [0, 1)
    const double r = std::sqrt(-2.0 * std::log(u1));
    m_spare = r * std::sin(2.0 * std::numbers::pi * u2);
    m_hasSpare = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 m_rng;
  double m_spare = 0.0;
  bool m_hasSpare = false;
};

//! Lowest circular natural frequency of a chain of masses joined by springs (coupling(i) joins dof i
//! and i+1) and tied to the ground by \p ground, by inverse iteration with a tridiagonal solve.
//! Returns 0 when nothing ties the chain to the ground.
double lowestFrequency(const Eigen::VectorXd& mass, const Eigen::VectorXd& coupling, const Eigen::VectorXd& ground) {
  const Eigen::Index n = mass.size();
  if (ground.sum() <= 0.0) return 0.0;
  Eigen::VectorXd diag = ground, x = Eigen::VectorXd::Ones(n), c(n), d(n);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    diag(i) += coupling(i);
    diag(i + 1) += coupling(i);
  }
  auto solve = [&](const Eigen::VectorXd& b) {  // Thomas algorithm for K y = b, off-diagonals -coupling
    Eigen::VectorXd y(n);
    c(0) = n > 1 ? -coupling(0) / diag(0) : 0.0;
    d(0) = b(0) / diag(0);
    for (Eigen::Index i = 1; i < n; ++i) {
      const double den = diag(i) + coupling(i - 1) * c(i - 1);
      c(i) = i + 1 < n ? -coupling(i) / den : 0.0;
      d(i) = (b(i) + coupling(i - 1) * d(i - 1)) / den;
    }
    y(n - 1) = d(n - 1);
    for (Eigen::Index i = n - 2; i >= 0; --i) y(i) = d(i) - c(i) * y(i + 1);
    return y;
  };
  for (int it = 0; it < 300; ++it) {
    x = solve(mass.cwiseProduct(x));
    x /= std::sqrt(x.cwiseProduct(mass).dot(x));
  }
  double kx = ground.cwiseProduct(x).dot(x);
  for (Eigen::Index i = 0; i + 1 < n; ++i) kx += coupling(i) * (x(i) - x(i + 1)) * (x(i) - x(i + 1));
  return std::sqrt(kx / x.cwiseProduct(mass).dot(x));
}

//! The standard law, or in a blow sequence the same law holding a locked-in force (ExtendedSoilLaw with its
//! defaults is the standard law; it reports the change from the locked-in force).
std::unique_ptr<ResistanceLaw> lockedLaw(const ElastoPlasticParams& p, double locked_N, bool sequence) {
  if (!sequence) return std::make_unique<ElastoPlasticLaw>(p);
  ExtendedSoilParams e;
  e.ultimate_N = p.ultimate_N;
  e.quake_m = p.quake_m;
  e.damping_Nspm = p.damping_Nspm;
  e.toe = p.toe;
  e.lockIn(locked_N);
  return std::make_unique<ExtendedSoilLaw>(e);
}

//! 1 / (integral of dx / EA) between depths \p a < \p b below the gauges: the static stiffness of the rod.
double rodStiffness(const PileModel& pile, double a, double b) {
  double flex = 0.0, top = 0.0;
  for (const PileSegment& seg : pile.segments()) {
    const double lo = std::max(a, top), hi = std::min(b, top + seg.length_m);
    if (hi > lo) flex += (hi - lo) / (seg.modulus_Pa * seg.area_m2);
    top += seg.length_m;
  }
  return 1.0 / flex;
}

}  // namespace

RecordGenerator::RecordGenerator(SynthModel model) : m_model(std::move(model)) { m_model.validate(); }

SynthResult RecordGenerator::generate() const { return generateBlow({}, 0.0, 0); }

std::vector<SynthResult> RecordGenerator::generateSequence(int blows) const {
  if (blows < 1 || blows > 100) throw std::invalid_argument("a blow sequence needs 1 to 100 blows");
  if (m_model.precompression_N > 0.0)
    throw std::invalid_argument("a blow sequence does not take a precompression (the head is not free at rest)");
  if (!m_model.effects.empty() || !m_model.faults.empty())
    throw std::invalid_argument("a blow sequence takes the soil and gauges without effects or faults");
  if (!m_model.pile.crackZones().empty())  // RestStateSolver's pile is linear; a cracked one is not
    throw std::invalid_argument("a blow sequence takes a pile without crack zones (the rest state is linear)");
  if (!m_model.pile.splices().empty())  // nor is a joint with slack
    throw std::invalid_argument("a blow sequence takes a pile without splices (the rest state is linear)");
  std::vector<SynthResult> out;
  std::vector<double> skin;
  double toe = 0.0;
  for (int b = 1; b <= blows; ++b) {
    out.push_back(generateBlow(skin, toe, b));
    skin = out.back().truth.residualSkinEnd_N;
    toe = out.back().truth.residualToeEnd_N;
  }
  return out;
}

SynthResult RecordGenerator::generateBlow(const std::vector<double>& skinStart_N, double toeStart_N,
                                          int sequenceBlow) const {
  SynthModel m = m_model;
  if (sequenceBlow > 0) {
    m.seed += static_cast<std::uint64_t>(sequenceBlow - 1);
    m.blow = std::to_string(sequenceBlow);
  }
  const HammerParams& h = m.hammer;

  // Pile below the gauges after effects, and the generator's lumped chain with one element above the gauges.
  PileModel pile = m.pile;
  for (const auto& e : m.effects) pile = e->modifyPile(pile);
  const int n = m.elements;
  const double L = pile.length();
  // Masses at the chain's nodes i dx (dx = chain length / n, PileModel::discretize); the gauges sit on spring
  // 0, at the boundary dx/2 below node 0, so the chain starts dx/2 above them and its toe node is at L:
  // dx = L / (n - 1/2). (A chain starting L/n above the gauges made the pile below them L + dx/2 long.)
  const double dx = L / (n - 0.5);
  std::vector<PileSegment> chainSegs{pile.segments().front()};
  chainSegs.front().length_m = 0.5 * dx;
  chainSegs.insert(chainSegs.end(), pile.segments().begin(), pile.segments().end());
  PileModel chainPile(chainSegs);
  if (!pile.crackZones().empty()) {  // the zones below the gauges, on the chain that starts dx/2 above them
    std::vector<PileCrackZone> zones = pile.crackZones();
    for (PileCrackZone& z : zones) {
      z.top_m += 0.5 * dx;
      z.bottom_m = std::min(z.bottom_m + 0.5 * dx, chainPile.length());
    }
    chainPile.setCrackZones(std::move(zones));
  }
  if (!pile.splices().empty()) {  // likewise the splices: the spring across each takes the joint's law
    std::vector<PileSplice> splices = pile.splices();
    for (PileSplice& sp : splices) sp.depth_m += 0.5 * dx;
    chainPile.setSplices(std::move(splices));
  }
  const LumpedPile chain = chainPile.discretize(n + 1);
  const int nodes = n + 1;  // node 0 above the gauges, node k+1 = soil element k
  const bool separateHelmet = h.pileCushion.has_value();
  Eigen::VectorXd mass = chain.mass;
  if (!separateHelmet) mass(0) += h.helmetMass_kg;
  mass(n) += pile.plug().mass_kg;  // the plug moves with the toe node (its dashpot acts there too)

  // Soil laws through the ResistanceLaw interface.
  const SynthSoilElements dist = SynthSoilElements::distribute(m.soil, n, L);
  std::vector<std::unique_ptr<ResistanceLaw>> skin(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    skin[kk] = lockedLaw({dist.skinUltimate_N[kk], m.soil.skinQuake_m, dist.skinDamping_Nspm[kk], false},
                         skinStart_N.empty() ? 0.0 : skinStart_N.at(kk), sequenceBlow > 0);
    for (const auto& e : m.effects) skin[kk] = e->decorate(k, false, std::move(skin[kk]));
  }
  std::unique_ptr<ResistanceLaw> toe =
      lockedLaw({m.soil.toeUltimate_N, m.soil.toeQuake_m, m.soil.toeDamping_Nspm, true}, toeStart_N, sequenceBlow > 0);
  for (const auto& e : m.effects) toe = e->decorate(n - 1, true, std::move(toe));

  // Time step: 0.25 of the element transit time, and small against hammer, soil and damper time scales.
  CushionSpring cushion(h.cushion);
  std::unique_ptr<CushionSpring> pileCushion;
  if (separateHelmet) pileCushion = std::make_unique<CushionSpring>(*h.pileCushion);
  double dtMax = 0.25 * chain.criticalTimeStep();
  auto limitOmega = [&](double stiffness, double mss) {
    if (stiffness > 0.0 && mss > 0.0) dtMax = std::min(dtMax, 0.2 / std::sqrt(stiffness / mss));
  };
  limitOmega(cushion.maxStiffness(), h.ramMass_kg);
  if (separateHelmet) {
    limitOmega(cushion.maxStiffness() + pileCushion->maxStiffness(), h.helmetMass_kg);
    limitOmega(pileCushion->maxStiffness(), mass(0));
  } else {
    limitOmega(cushion.maxStiffness(), mass(0));
  }
  for (int k = 0; k < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double nodeMass = mass(k + 1);
    double ks = dist.skinUltimate_N[kk] > 0.0 ? dist.skinUltimate_N[kk] / m.soil.skinQuake_m : 0.0;
    double d = dist.skinDamping_Nspm[kk];
    if (k == n - 1) {
      if (m.soil.toeUltimate_N > 0.0) ks += m.soil.toeUltimate_N / m.soil.toeQuake_m;
      d += m.soil.toeDamping_Nspm + pile.plug().damping_Nspm;
    }
    limitOmega(ks, nodeMass);
    if (d > 0.0) dtMax = std::min(dtMax, 0.2 * nodeMass / d);
  }
  // The precompression ramp lasts at least 6 periods of the lowest mode of helmet, pile and elastic
  // soil (more for a ramp still steepening at impact, minimumRampPeriods): a cycloidal ramp of n periods
  // leaves a free vibration of at most 1 / (pi n (n^2 - 1)) of the static response, so at impact the soil
  // springs carry S_p in static equilibrium (App. B).
  double rampTime = m.precompressionRamp_Lc * pile.travelTime();
  if (m.precompression_N > 0.0) {
    const int off = separateHelmet ? 1 : 0;
    Eigen::VectorXd modeMass = Eigen::VectorXd::Zero(nodes + off), modeK = Eigen::VectorXd::Zero(nodes + off - 1);
    Eigen::VectorXd modeGround = Eigen::VectorXd::Zero(nodes + off);
    if (separateHelmet) {
      modeMass(0) = h.helmetMass_kg;
      modeK(0) = h.pileCushion->stiffness_Npm;
    }
    modeMass.tail(nodes) = mass;
    modeK.tail(nodes - 1) = chain.stiffness;
    for (int k = 0; k < n; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (dist.skinUltimate_N[kk] > 0.0) modeGround(off + k + 1) += dist.skinUltimate_N[kk] / m.soil.skinQuake_m;
    }
    if (m.soil.toeUltimate_N > 0.0) modeGround(off + n) += m.soil.toeUltimate_N / m.soil.toeQuake_m;
    const double omega1 = lowestFrequency(modeMass, modeK, modeGround);
    const double periods = minimumRampPeriods(m.precompressionRampShape);
    if (omega1 > 0.0) rampTime = std::max(rampTime, periods * 2.0 * std::numbers::pi / omega1);
  }
  const double Ts = 1.0 / m.record.sampling_Hz;
  const long sub = std::max(1L, static_cast<long>(std::ceil(Ts / dtMax - 1e-9)));
  const double dt = Ts / static_cast<double>(sub);

  // Timeline: step k = 0 is impact; samples every `sub` steps from the record start.
  const double Lc = pile.travelTime();
  const long nPre = std::lround(m.record.preImpact_s * m.record.sampling_Hz);
  const long nPost = static_cast<long>(std::ceil(m.record.durationAfterImpact_Lc * Lc * m.record.sampling_Hz));
  const long nSamples = nPre + nPost + 1;
  const double impactTime = static_cast<double>(nPre) * Ts;
  long kStart = -nPre * sub;
  if (m.precompression_N > 0.0) kStart = std::min(kStart, -static_cast<long>(std::ceil(rampTime / dt)));
  const long kEnd = nPost * sub;
  const double Sp = m.precompression_N;
  const RampShape rampShape = m.precompressionRampShape;
  auto precompression = [&](double tRel) {
    if (Sp <= 0.0) return 0.0;
    return Sp * rampFraction(rampShape, (tRel + rampTime) / rampTime);
  };

  std::vector<double> maxD(static_cast<std::size_t>(n) + 1, 0.0);
  double precompressionWork = 0.0;
  SynthHistory hist;
  hist.time_s.resize(nSamples);
  hist.force_N.resize(nSamples);
  hist.velocity_mps.resize(nSamples);
  hist.acceleration_mps2.resize(nSamples);
  hist.displacement_m.resize(nSamples);
  hist.toeStatic_N.resize(nSamples);
  hist.toeDamping_N.resize(nSamples);
  hist.soilResistance_N.resize(nSamples);
  hist.pileMomentum_Ns.resize(nSamples);
  double stepUsed = dt;

  if (m.pileModel == PileModelKind::Characteristics) {
    CharacteristicsPileRun run;
    run.pile = &pile;
    run.hammer = &h;
    run.topMass_kg = mass(0);  // the half element above the gauges (and the helmet unless it is separate)
    run.dtMax = dtMax;
    run.samplingInterval_s = Ts;
    run.nPre = nPre;
    run.nSamples = nSamples;
    run.impactTime_s = impactTime;
    run.start_s = static_cast<double>(kStart) * dt;
    run.end_s = static_cast<double>(kEnd) * dt;
    run.precompression = precompression;
    for (int k = 0; k < n; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const double top = k == 0 ? 0.0 : dist.bottom_m[kk - 1];
      run.skinDepth_m.push_back(0.5 * (top + dist.bottom_m[kk]));
      run.skin.push_back(skin[kk].get());
    }
    run.toe = toe.get();
    runCharacteristicsPile(run, hist, maxD, precompressionWork, stepUsed);
  } else {
    // State: pile nodes, helmet (when separate), ram. Velocities at half steps.
    Eigen::VectorXd u = Eigen::VectorXd::Zero(nodes), v = Eigen::VectorXd::Zero(nodes);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(nodes), a = Eigen::VectorXd::Zero(nodes);
    Eigen::VectorXd spring(nodes - 1);
    // Splices (PileSplice) on their springs: k (w - s) in contact, 0 in the slack, max(k (w - w_t), -T) in
    // tension, w_t following w down when the joint slips, as LumpedMassSolver; explicit here like the cracks.
    std::vector<double> spliceEngage(chain.splices.size(), 0.0);  // w_t per splice
    double uh = 0.0, vh = 0.0, ur = 0.0, vr = 0.0;
    bool ramActive = false;

    // Gauge acceleration at every integration step: the recorded samples are its mean over each sample
    // interval (an ideal anti-alias filter of the recorder). Point samples of the node-level ringing would
    // alias, and their trapezoid integral would drift away from the true velocity.
    std::vector<double> gaugeAccel;
    gaugeAccel.reserve(static_cast<std::size_t>(kEnd - kStart + 1));
    for (long k = kStart; k <= kEnd; ++k) {
      const double tRel = static_cast<double>(k) * dt;
      const double tRec = impactTime + tRel;
      if (k == 0) {  // the ram touches the cushion: unstressed cushion, ram at v_h
        ramActive = true;
        ur = separateHelmet ? uh : u(0);
        vr = h.impactVelocity_mps;
      }
      const double uTopHammer = separateHelmet ? uh : u(0);
      const double cushionC = ramActive ? ur - uTopHammer : 0.0;
      const double Fc = ramActive ? cushion.force(cushionC) : 0.0;
      const double P = precompression(tRel);
      const double pcC = separateHelmet ? uh - u(0) : 0.0;
      const double Fpc = separateHelmet ? pileCushion->force(pcC) : 0.0;

      for (int i = 0; i + 1 < nodes; ++i) spring(i) = chain.stiffness(i) * (u(i) - u(i + 1));  // compression +
      for (const CrackedSpring& c : chain.cracked)  // cracked in tension: r k w for w < 0 (PileCrackZone)
        if (spring(c.index) < 0.0) spring(c.index) *= c.tensionRatio;
      for (std::size_t q = 0; q < chain.splices.size(); ++q) {
        const SpliceJoint& jt = chain.splices[q];
        const double kj = chain.stiffness(jt.index);
        const double w = u(jt.index) - u(jt.index + 1);
        double fj = 0.0;
        if (w > jt.slack_m) {
          fj = kj * (w - jt.slack_m);
        } else if (w < spliceEngage[q]) {
          fj = kj * (w - spliceEngage[q]);
          if (fj < -jt.tensionLimit_N) {  // the joint slips open: the engagement follows w
            fj = -jt.tensionLimit_N;
            spliceEngage[q] = w + jt.tensionLimit_N / kj;
          }
        }
        spring(jt.index) = fj;
      }
      f.setZero();
      f(0) = separateHelmet ? Fpc : Fc + P;
      for (int i = 0; i + 1 < nodes; ++i) {
        f(i) -= spring(i);
        f(i + 1) += spring(i);
      }
      SoilForce toeForce;
      double soilSum = 0.0;
      for (int k2 = 0; k2 < n; ++k2) {
        const int node = k2 + 1;
        const SoilForce r = skin[static_cast<std::size_t>(k2)]->trial(u(node), v(node), tRec);
        f(node) -= r.total();
        soilSum += r.total();
        auto& md = maxD[static_cast<std::size_t>(k2)];
        md = std::max(md, std::fabs(r.dampingForce));
      }
      toeForce = toe->trial(u(n), v(n), tRec);
      f(n) -= toeForce.total() + pile.plug().damping_Nspm * v(n);
      maxD[static_cast<std::size_t>(n)] = std::max(maxD[static_cast<std::size_t>(n)], std::fabs(toeForce.dampingForce));

      // Commit the laws at (u_n, v_{n-1/2}).
      for (int k2 = 0; k2 < n; ++k2) skin[static_cast<std::size_t>(k2)]->commit(u(k2 + 1), v(k2 + 1), tRec);
      toe->commit(u(n), v(n), tRec);
      if (ramActive) cushion.commit(cushionC);
      if (separateHelmet) pileCushion->commit(pcC);

      // Leapfrog update.
      a = f.cwiseQuotient(mass);
      const Eigen::VectorXd vOld = v;
      v += dt * a;
      gaugeAccel.push_back(0.5 * (a(0) + a(1)));
      const double ah = separateHelmet ? (Fc + P - Fpc) / h.helmetMass_kg : 0.0;
      vh += dt * ah;
      const double ar = ramActive ? -Fc / h.ramMass_kg : 0.0;
      vr += dt * ar;
      if (k >= 0) precompressionWork += P * dt * (separateHelmet ? vh : v(0));

      if (k >= -nPre * sub && (k + nPre * sub) % sub == 0) {
        const long j = (k + nPre * sub) / sub;
        hist.time_s(j) = tRec;
        hist.force_N(j) = spring(0);
        hist.velocity_mps(j) = 0.25 * (vOld(0) + v(0) + vOld(1) + v(1));
        hist.acceleration_mps2(j) = 0.5 * (a(0) + a(1));
        hist.displacement_m(j) = 0.5 * (u(0) + u(1));
        hist.toeStatic_N(j) = toeForce.staticForce;
        hist.toeDamping_N(j) = toeForce.dampingForce;
        hist.soilResistance_N(j) = soilSum + toeForce.total();
        hist.pileMomentum_Ns(j) = 0.5 * mass.tail(n).dot(vOld.tail(n) + v.tail(n));
      }
      u += dt * v;
      if (separateHelmet) uh += dt * vh;
      if (ramActive) ur += dt * vr;
    }

    // The accelerometers report the box average of the gauge acceleration over [t_j - Ts/2, t_j + Ts/2]
    // (half weights at both ends): an ideal anti-alias filter, so that the trapezoid integral of the
    // sampled acceleration follows the velocity although the fine chain rings above the Nyquist rate.
    for (long j = 0; j < nSamples; ++j) {
      const long centre = j * sub - nPre * sub - kStart;
      const long half = sub / 2;
      double sum = 0.0;
      double weight = 0.0;
      for (long q = centre - half; q <= centre + half; ++q) {
        if (q < 0 || q >= static_cast<long>(gaugeAccel.size())) continue;
        const double w = (sub % 2 == 0 && (q == centre - half || q == centre + half)) ? 0.5 : 1.0;
        sum += w * gaugeAccel[static_cast<std::size_t>(q)];
        weight += w;
      }
      if (weight > 0.0) hist.acceleration_mps2(j) = sum / weight;
    }
  }

  // Truth.
  SynthResult res;
  SynthTruth& t = res.truth;
  if (sequenceBlow > 0) {
    // The rest state on the generator's own pile: the characteristics pile's soil acts at the element
    // centres and the toe at L (springs of the rod between them); the lumped chain's at its nodes.
    std::vector<RestSpring> springs;
    Eigen::VectorXd k;
    if (m.pileModel == PileModelKind::Characteristics) {
      k.resize(n);
      std::vector<double> x;
      for (int e = 0; e < n; ++e)
        x.push_back(0.5 * ((e == 0 ? 0.0 : dist.bottom_m[static_cast<std::size_t>(e - 1)]) +
                           dist.bottom_m[static_cast<std::size_t>(e)]));
      x.push_back(L);
      for (int e = 0; e < n; ++e)
        k(e) = rodStiffness(pile, x[static_cast<std::size_t>(e)], x[static_cast<std::size_t>(e) + 1]);
      for (int e = 0; e < n; ++e) springs.push_back({e, skin[static_cast<std::size_t>(e)].get()});
      springs.push_back({n, toe.get()});
    } else {
      k = chain.stiffness;
      for (int e = 0; e < n; ++e) springs.push_back({e + 1, skin[static_cast<std::size_t>(e)].get()});
      springs.push_back({n, toe.get()});
    }
    const RestState rest = RestStateSolver(k).solve(springs, Eigen::VectorXd(), static_cast<double>(kEnd) * dt);
    if (!rest.converged()) throw std::runtime_error("blow " + std::to_string(sequenceBlow) + ": " + rest.message);
    t.sequenceBlow = sequenceBlow;
    t.restMessage = rest.message;
    for (int e = 0; e < n; ++e) {
      const auto ee = static_cast<std::size_t>(e);
      t.residualSkinStart_N.push_back(skin[ee]->lockedInForce());
      t.residualSkinEnd_N.push_back(skin[ee]->lockedInForce() + rest.springForce_N(e));
    }
    t.residualToeStart_N = toe->lockedInForce();
    t.residualToeEnd_N = toe->lockedInForce() + rest.springForce_N(n);
  }
  t.generator = kGenerator;
  t.seed = m.seed;
  t.model = m.source.is_null() ? m.toJson() : m.source;
  t.impactTime_s = impactTime;
  t.precompression_N = Sp;
  t.pile = pile;
  for (int k = 0; k < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    t.soil.push_back({dist.bottom_m[kk], skin[kk]->ultimate(), m.soil.skinQuake_m, dist.skinDamping_Nspm[kk], false});
    t.shaftUltimate_N += skin[kk]->ultimate();
    t.skinDamping_Nspm += dist.skinDamping_Nspm[kk];
  }
  t.soil.push_back({L, toe->ultimate(), m.soil.toeQuake_m, m.soil.toeDamping_Nspm, true});
  t.toeUltimate_N = toe->ultimate();
  t.toeDamping_Nspm = m.soil.toeDamping_Nspm;
  t.totalUltimate_N = t.shaftUltimate_N + t.toeUltimate_N;
  for (double d : maxD) t.maxDamping_N += d;
  const double u0 = hist.displacement_m(nPre);
  const Eigen::VectorXd after = hist.displacement_m.tail(nSamples - nPre).array() - u0;
  t.maxTopDisplacement_m = after.maxCoeff();
  t.finalTopDisplacement_m = after(after.size() - 1);
  t.precompressionDisplacement_m = u0;
  t.maxTopVelocity_mps = hist.velocity_mps.tail(nSamples - nPre).maxCoeff();
  t.ramEnergy_J = h.kineticEnergy_J();
  t.timeStep_s = stepUsed;
  t.precompressionRamp_s = m.precompression_N > 0.0 ? rampTime : 0.0;
  t.elements = n;
  for (const auto& e : m.effects) t.effects.push_back(e->toJson());
  t.units = m.units;
  res.precompressionWork_J = precompressionWork;

  // Record: imperfect channels with seeded noise.
  Record& rec = res.record;
  rec.name = m.name;
  rec.blow = m.blow;
  rec.pile = m.pile;
  rec.time_s = Eigen::VectorXd::LinSpaced(nSamples, 0.0, static_cast<double>(nSamples - 1) * Ts);
  rec.motionKind = MotionKind::Acceleration;
  rec.sourceUnits = m.units;
  rec.extraMetadata = {{"generator", kGenerator}, {"seed", std::to_string(m.seed)}};
  Gaussian noise(m.seed);
  const double sdF = m.record.forceNoise * hist.force_N.lpNorm<Eigen::Infinity>();
  const double sdA = m.record.accelNoise * hist.acceleration_mps2.lpNorm<Eigen::Infinity>();
  // Signal lag: the force channels record the gauge force tau late (linear interpolation between samples).
  double lag = 0.0;
  for (const auto& e : m.effects) lag += e->forceLag_s();
  Eigen::VectorXd recordedForce = hist.force_N;
  if (lag != 0.0) {
    for (long j = 0; j < nSamples; ++j) {
      const double s =
          std::clamp(static_cast<double>(j) - lag * m.record.sampling_Hz, 0.0, static_cast<double>(nSamples - 1));
      const auto i = std::min(static_cast<long>(s), nSamples - 2);
      const double w = s - static_cast<double>(i);
      recordedForce(j) = (1.0 - w) * hist.force_N(i) + w * hist.force_N(i + 1);
    }
  }
  for (std::size_t c = 0; c < 2; ++c) {
    Eigen::VectorXd ch(nSamples);
    for (long j = 0; j < nSamples; ++j) ch(j) = m.record.forceGains[c] * recordedForce(j) + sdF * noise.next();
    rec.force_N.push_back(ch);
  }
  for (std::size_t c = 0; c < 2; ++c) {
    Eigen::VectorXd ch(nSamples);
    for (long j = 0; j < nSamples; ++j)
      ch(j) = m.record.accelGains[c] * hist.acceleration_mps2(j) + m.record.accelOffsets_mps2[c] + sdA * noise.next();
    rec.motion.push_back(ch);
  }
  // Measurement faults (issue #15) act on the noisy channels, so the noise is that of the sound record.
  for (const auto& fault : m.faults) {
    fault->apply(rec, hist, impactTime);
    t.faults.push_back(fault->toJson());
  }
  res.signals = std::move(hist);
  return res;
}

}  // namespace dm
