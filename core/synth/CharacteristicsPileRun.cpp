#include "synth/CharacteristicsPileRun.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pile/CharacteristicsMesh.h"
#include "solver/NodeEquation.h"
#include "synth/CushionSpring.h"

namespace dm {

namespace {

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double tt) {
  if (tt <= t.front()) return y.front();
  if (tt >= t.back()) return y.back();
  const auto it = std::upper_bound(t.begin(), t.end(), tt);
  const auto i = static_cast<std::size_t>(it - t.begin()) - 1;
  const double w = (tt - t[i]) / (t[i + 1] - t[i]);
  return (1.0 - w) * y[i] + w * y[i + 1];
}

}  // namespace

void runCharacteristicsPile(const CharacteristicsPileRun& run, SynthHistory& hist, std::vector<double>& maxD,
                            double& work, double& dtUsed) {
  if (!run.pile || !run.hammer || !run.toe || run.skin.size() != run.skinDepth_m.size() || !(run.topMass_kg > 0.0))
    throw std::invalid_argument("characteristics generator: incomplete run");
  const HammerParams& h = *run.hammer;
  // Cells no longer than the generator's step; rounding to the nearest cell count may lengthen dt by a
  // fraction of a cell, so ask for a little less.
  const CharacteristicsMesh mesh = CharacteristicsMesh::build(*run.pile, 0.9 * run.dtMax);
  const double dt = mesh.dt;
  const double hh = 0.5 * dt;
  dtUsed = dt;
  const int cells = mesh.cells();
  const int nodes = cells + 1;
  const Eigen::VectorXd& Z = mesh.cellImpedance;
  const Eigen::VectorXd nodeMass = mesh.asLumpedPile().mass;

  // Laws at nodes: each soil element at the node nearest its centre (below the gauge node), the toe last.
  std::vector<std::vector<ResistanceLaw*>> at(static_cast<std::size_t>(nodes));
  std::vector<std::vector<std::size_t>> elementAt(static_cast<std::size_t>(nodes));
  for (std::size_t k = 0; k < run.skin.size(); ++k) {
    const auto it = std::lower_bound(mesh.nodeDepth_m.data(), mesh.nodeDepth_m.data() + nodes, run.skinDepth_m[k]);
    auto j = static_cast<int>(it - mesh.nodeDepth_m.data());
    if (j > 0 && j < nodes && run.skinDepth_m[k] - mesh.nodeDepth_m(j - 1) < mesh.nodeDepth_m(j) - run.skinDepth_m[k])
      --j;
    j = std::clamp(j, 1, nodes - 1);
    at[static_cast<std::size_t>(j)].push_back(run.skin[k]);
    elementAt[static_cast<std::size_t>(j)].push_back(k);
  }
  at.back().push_back(run.toe);
  elementAt.back().push_back(run.skin.size());

  const bool separateHelmet = h.pileCushion.has_value();
  CushionSpring cushion(h.cushion);
  std::unique_ptr<CushionSpring> pileCushion;
  if (separateHelmet) pileCushion = std::make_unique<CushionSpring>(*h.pileCushion);

  // The plug at the toe node (PilePlug), trapezoidal in its inertia as in CharacteristicsSolver:
  // (Z + c + 2m/dt) v + R = 2 W_d + 2m v_old/dt + G_old, G = m a = 2 W_d - (Z + c) v - R.
  const PilePlug& plug = run.pile->plug();
  const double plugImpedance = plug.damping_Nspm + 2.0 * plug.mass_kg / dt;
  double plugInertia = 0.0;

  // Splices (PileSplice) at their mesh nodes, two faces rigid in contact as in CharacteristicsSolver: the soil
  // and the node's state on the upper face, the lower face's state and the joint's here.
  struct SpliceFace {
    double slack = 0.0, limit = 0.0;
    double wT = 0.0;              // tension engagement w_t (follows w down when the joint slips)
    double uLo = 0.0, vLo = 0.0;  // the lower face
    double force = 0.0;           // the joint force, compression +
  };
  std::vector<SpliceFace> faces;
  std::vector<int> spliceAt(static_cast<std::size_t>(nodes), -1);
  for (const SpliceJoint& jt : mesh.splices) {
    if (spliceAt[static_cast<std::size_t>(jt.index)] >= 0)
      throw std::invalid_argument("characteristics generator: two splices at one node; refine the mesh");
    spliceAt[static_cast<std::size_t>(jt.index)] = static_cast<int>(faces.size());
    faces.push_back({jt.slack_m, jt.tensionLimit_N});
  }

  Eigen::VectorXd down = Eigen::VectorXd::Zero(cells), up = down, downNew = down, upNew = down;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nodes), v = u, vOld = u;
  double uh = 0.0, vh = 0.0, ur = 0.0, vr = 0.0;
  bool ramActive = false;
  work = 0.0;
  maxD.assign(run.skin.size() + 1, 0.0);

  const long kStart = static_cast<long>(std::floor(run.start_s / dt));
  const long kEnd = static_cast<long>(std::ceil(run.end_s / dt)) + 1;
  const std::size_t steps = static_cast<std::size_t>(kEnd - kStart + 1);
  std::vector<double> tFine, fFine, vFine, aFine, uFine, toeS, toeD, soil, momentum;
  for (auto* vec : {&tFine, &fFine, &vFine, &aFine, &uFine, &toeS, &toeD, &soil, &momentum}) vec->reserve(steps);

  for (long k = kStart; k <= kEnd; ++k) {
    const double tRel = static_cast<double>(k) * dt;
    const double tRec = run.impactTime_s + tRel;
    if (!ramActive && tRel >= 0.0) {  // the ram touches the cushion: unstressed cushion, ram at v_h
      ramActive = true;
      ur = separateHelmet ? uh : u(0);
      vr = h.impactVelocity_mps;
    }
    // Hammer forces from the last state (explicit, as in the lumped generator; dtMax keeps it stable).
    const double uTopHammer = separateHelmet ? uh : u(0);
    const double cushionC = ramActive ? ur - uTopHammer : 0.0;
    const double Fc = ramActive ? cushion.force(cushionC) : 0.0;
    const double P = run.precompression ? run.precompression(tRel) : 0.0;
    const double pcC = separateHelmet ? uh - u(0) : 0.0;
    const double Fpc = separateHelmet ? pileCushion->force(pcC) : 0.0;
    const double Ftop = separateHelmet ? Fpc : Fc + P;
    if (ramActive) cushion.commit(cushionC);
    if (separateHelmet) pileCushion->commit(pcC);

    // Gauge node with the mass above the gauges: M (v - v_old)/dt + (2 W_u + Z v) = F_top.
    const double M = run.topMass_kg;
    v(0) = (M * vOld(0) / dt + Ftop - 2.0 * up(0)) / (M / dt + Z(0));
    u(0) += hh * (vOld(0) + v(0));
    const double gaugeForce = 2.0 * up(0) + Z(0) * v(0);
    downNew(0) = gaugeForce - up(0);
    double soilSum = 0.0, toeStatic = 0.0, toeDamping = 0.0;
    for (int i = 1; i < nodes; ++i) {
      const bool isToe = i == cells;
      const double wd = down(i - 1);
      const double wu = isToe ? 0.0 : up(i);
      const bool plugHere = isToe && !plug.empty();
      const double zs = Z(i - 1) + (isToe ? 0.0 : Z(i)) + (plugHere ? plugImpedance : 0.0);
      const double drive = 2.0 * (wd - wu) + (plugHere ? 2.0 * plug.mass_kg / dt * vOld(i) + plugInertia : 0.0);
      const auto& laws = at[static_cast<std::size_t>(i)];
      // The node's velocity under impedance z and drive: z v + R(v) = drive.
      const auto nodeVelocity = [&](double z, double drv) {
        if (laws.empty()) return drv / z;
        const double uBase = u(i) + hh * vOld(i);
        const auto g = [&](double vv) {
          double r = 0.0;
          for (const ResistanceLaw* law : laws) r += law->trial(uBase + hh * vv, vv, tRec).total();
          return z * vv + r - drv;
        };
        return solveNodeEquation(g, z, vOld(i));
      };
      const int sp = spliceAt[static_cast<std::size_t>(i)];
      double jointForce = 0.0;
      if (sp < 0) {
        v(i) = nodeVelocity(zs, drive);
      } else {
        // The joint force F from the shortening w(F) = u_up(F) - u_lo(F), which falls as F grows (upper face
        // Z_a v + R = 2 W_d - F, lower face Z_b v = F - 2 W_u): contact F > 0 with w = s; slack F = 0; tension
        // F < 0 with w = w_t, at most T, beyond which the joint slips (CharacteristicsSolver's spliceStep).
        SpliceFace& face = faces[static_cast<std::size_t>(sp)];
        const double za = Z(i - 1), zb = Z(i);
        const double uBase = u(i) + hh * vOld(i), loBase = face.uLo + hh * face.vLo;
        const auto shortening = [&](double force) {
          return uBase + hh * nodeVelocity(za, 2.0 * wd - force) - (loBase + hh * (force - 2.0 * wu) / zb);
        };
        const double compliance = hh * (1.0 / za + 1.0 / zb);  // -dw/dF without soil
        const auto forceAt = [&](double w0, double target, double guess) {
          if (laws.empty()) return (w0 - target) / compliance;
          return solveNodeEquation([&](double force) { return target - shortening(force); }, hh / zb, guess);
        };
        const double w0 = shortening(0.0);
        bool slip = false;
        if (w0 > face.slack) {
          jointForce = forceAt(w0, face.slack, std::max(face.force, 0.0));
        } else if (w0 < face.wT) {
          jointForce = forceAt(w0, face.wT, std::min(face.force, 0.0));
          if (jointForce < -face.limit) {
            jointForce = -face.limit;
            slip = true;
          }
        }
        v(i) = nodeVelocity(za, 2.0 * wd - jointForce);
        face.vLo = (jointForce - 2.0 * wu) / zb;
        face.uLo = loBase + hh * face.vLo;
        if (slip) face.wT = uBase + hh * v(i) - face.uLo;
        face.force = jointForce;
      }
      u(i) += hh * (vOld(i) + v(i));
      double nodeSoil = 0.0;
      for (std::size_t q = 0; q < laws.size(); ++q) {
        const SoilForce r = laws[q]->trial(u(i), v(i), tRec);
        laws[q]->commit(u(i), v(i), tRec);
        soilSum += r.total();
        nodeSoil += r.total();
        const std::size_t e = elementAt[static_cast<std::size_t>(i)][q];
        maxD[e] = std::max(maxD[e], std::fabs(r.dampingForce));
        if (laws[q] == run.toe) {
          toeStatic = r.staticForce;
          toeDamping = r.dampingForce;
        }
      }
      if (plugHere) plugInertia = 2.0 * wd - (Z(i - 1) + plug.damping_Nspm) * v(i) - nodeSoil;
      const double fAbove = 2.0 * wd - Z(i - 1) * v(i);
      upNew(i - 1) = fAbove - wd;
      if (sp >= 0)
        downNew(i) = jointForce - wu;  // the lower face carries the joint force into the cell below
      else if (!isToe)
        downNew(i) = 2.0 * wu + Z(i) * v(i) - wu;
    }
    down.swap(downNew);
    up.swap(upNew);

    // Ram and separate helmet (leapfrog, as in the lumped generator).
    const double ah = separateHelmet ? (Fc + P - Fpc) / h.helmetMass_kg : 0.0;
    vh += dt * ah;
    uh += dt * vh;
    if (ramActive) {
      vr += dt * (-Fc / h.ramMass_kg);
      ur += dt * vr;
    }
    if (tRel >= 0.0) work += P * dt * (separateHelmet ? vh : v(0));
    if (!v.allFinite()) throw std::invalid_argument("characteristics generator: the run diverged");

    tFine.push_back(tRec);
    fFine.push_back(gaugeForce);
    vFine.push_back(v(0));
    aFine.push_back((v(0) - vOld(0)) / dt);
    uFine.push_back(u(0));
    toeS.push_back(toeStatic);
    toeD.push_back(toeDamping);
    soil.push_back(soilSum);
    double pileMomentum = nodeMass.dot(v);      // the pile below the gauges
    for (const SpliceJoint& jt : mesh.splices)  // a splice node's lower half moves with the lower face
      pileMomentum += 0.5 * nodeMass(jt.index) *
                      (faces[static_cast<std::size_t>(spliceAt[static_cast<std::size_t>(jt.index)])].vLo - v(jt.index));
    momentum.push_back(pileMomentum);
    vOld = v;
  }

  // The record's samples: interpolated states, and the acceleration averaged over each sampling interval.
  const double Ts = run.samplingInterval_s;
  for (long j = 0; j < run.nSamples; ++j) {
    const double tt = static_cast<double>(j) * Ts;
    const auto jj = static_cast<Eigen::Index>(j);
    hist.time_s(jj) = tt;
    hist.force_N(jj) = interpolate(tFine, fFine, tt);
    hist.velocity_mps(jj) = interpolate(tFine, vFine, tt);
    hist.displacement_m(jj) = interpolate(tFine, uFine, tt);
    hist.toeStatic_N(jj) = interpolate(tFine, toeS, tt);
    hist.toeDamping_N(jj) = interpolate(tFine, toeD, tt);
    hist.soilResistance_N(jj) = interpolate(tFine, soil, tt);
    hist.pileMomentum_Ns(jj) = interpolate(tFine, momentum, tt);
    // Mean acceleration over [tt - Ts/2, tt + Ts/2] = (v(tt + Ts/2) - v(tt - Ts/2)) / Ts.
    hist.acceleration_mps2(jj) =
        (interpolate(tFine, vFine, tt + 0.5 * Ts) - interpolate(tFine, vFine, tt - 0.5 * Ts)) / Ts;
  }
}

}  // namespace dm
