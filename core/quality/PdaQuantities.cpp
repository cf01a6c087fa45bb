#include "quality/PdaQuantities.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "record/TravellingWaves.h"
#include "simplified/SimplifiedMethods.h"

namespace dm {

namespace {

using Vec = Eigen::VectorXd;

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

}  // namespace

void PdaOptions::validate() const {
  if (!(caseDamping >= 0.0 && caseDamping <= kMaxCaseDamping))
    throw std::invalid_argument("Case damping J_c must be in [0, 1.5], got " + std::to_string(caseDamping));
  if (!(rmxWindow_s > 0.0) || !std::isfinite(rmxWindow_s)) throw std::invalid_argument("RMX window must be positive");
  if (ratedEnergy_J && !(*ratedEnergy_J > 0.0 && std::isfinite(*ratedEnergy_J)))
    throw std::invalid_argument("rated energy must be positive");
}

PdaQuantities PdaQuantities::compute(const BlowSignals& b, const ChannelSignals* channels, const PdaOptions& o) {
  o.validate();
  const int n = b.size();
  const int i0 = b.impactIndex();
  if (n < 3 || i0 >= n - 1) throw std::invalid_argument("PDA quantities need samples after impact");
  const double z = b.impedance_Nspm;
  const double area = b.pile.segments().front().area_m2;
  const double sp = b.precompression_N;
  const Vec f = b.force.array() + sp;
  PdaQuantities q;
  q.caseDamping = o.caseDamping;
  q.fmx_N = f.tail(n - i0).maxCoeff();
  q.vmx_mps = b.velocity.tail(n - i0).maxCoeff();
  const Vec u = b.displacement.tail(n - i0).array() - b.displacement(i0);
  q.dmx_m = u.maxCoeff();
  q.dfn_m = u(u.size() - 1);
  double e = 0.0;
  for (int i = i0 + 1; i < n; ++i) {
    e += 0.5 * (f(i) * b.velocity(i) + f(i - 1) * b.velocity(i - 1)) * (b.t(i) - b.t(i - 1));
    q.emx_J = std::max(q.emx_J, e);
  }
  if (o.ratedEnergy_J) q.etr = q.emx_J / *o.ratedEnergy_J;
  q.csx_Pa = q.fmx_N / area;
  q.csi_Pa = q.csx_Pa;
  if (channels != nullptr)
    for (std::size_t k = 0; k < channels->force_N.size(); ++k)
      q.csi_Pa =
          std::max(q.csi_Pa, (channels->force_N[k].tail(n - i0).maxCoeff() + channels->precompression_N[k]) / area);

  const Vec zv = z * b.velocity;
  const Vec wd = waveDown(f, zv);
  const Vec wu = waveUp(f, zv);
  const double dt = b.sampleInterval();
  const double k2L = b.twoLoverC() / dt;
  const int kL = static_cast<int>(std::lround(b.travelTime_s / dt));
  const double toeArea = b.pile.segments().back().area_m2;
  double csb = 0.0;
  for (int i = i0; i < n && b.t(i) + b.twoLoverC() <= b.t(n - 1); ++i)
    csb = std::max(csb, wd(i) + b.interpolate(wu, b.t(i) + b.twoLoverC()));
  q.csb_Pa = csb / toeArea;
  double tension = 0.0;
  for (int i = i0; i < n; ++i)
    for (int k = 0; k <= kL && i + k < n; ++k)
      if (i - k >= 0) tension = std::max(tension, -(wd(i - k) + wu(i + k)));
  q.tsx_Pa = tension / area;

  // BTA: the peak of the input wave and its rise time, then the largest drop of WU within one rise time.
  {
    const int iLc = std::min(n - 1, i0 + kL);
    Eigen::Index kp = 0;
    wd.segment(i0, iLc - i0 + 1).maxCoeff(&kp);
    const int ip = i0 + static_cast<int>(kp);
    const int rise = std::max(1, ip - i0);
    Vec wus = wu;
    for (int i = 2; i + 2 < n; ++i) wus(i) = wu.segment(i - 2, 5).mean();
    const int pre = std::max(3, i0 - static_cast<int>(std::lround(0.2e-3 / dt)));
    double noise = 0.0;
    if (pre > 3) {
      const Vec seg = wu.head(pre);
      noise = std::sqrt((seg.array() - seg.mean()).square().mean());
    }
    const int lo = ip + rise;
    const int hi = std::min(n - 1, i0 + static_cast<int>(std::floor(0.97 * k2L)));
    double worst = 0.0;
    int at = -1, from = -1;
    for (int i = lo; i <= hi; ++i) {
      Eigen::Index km = 0;
      const double recentMax = wus.segment(i - rise, rise + 1).maxCoeff(&km);
      const double drop = recentMax - wus(i);
      if (drop > worst) {
        worst = drop;
        at = i;
        from = i - rise + static_cast<int>(km);
      }
    }
    // Rausche and Goble's correction for the resistance above the drop: the wave arriving there is the
    // input less half of that resistance, which shows at the top as the rise of WU from the input peak to
    // the start of the drop. Resistance and damping below it still fill part of the drop, so beta reads
    // high where the shaft is strong (the README says so).
    const double above = from >= 0 ? std::max(0.0, wus(from) - wus(ip)) : 0.0;
    if (at >= 0 && worst > 4.0 * noise && wd(ip) - above > 0.0) {
      const double r = -worst / (wd(ip) - above);
      q.bta = (1.0 + r) / (1.0 - r);
      q.btaDepth_m = b.pile.waveSpeedAtTop() * (b.t(at) - b.t(ip)) / 2.0;
    }
  }
  try {
    q.rsp_N = caseRsp(b, o.caseDamping);
    q.rmx_N = caseRmx(b, o.caseDamping, o.rmxWindow_s).rmx_N;
  } catch (const std::invalid_argument&) {
    // Record shorter than t_m + 2L/c: RSP and RMX stay unknown.
  }
  return q;
}

nlohmann::json PdaQuantities::toJson() const {
  return {{"FMX_N", fmx_N},      {"VMX_mps", vmx_mps},  {"DMX_m", dmx_m},   {"DFN_m", dfn_m},
          {"EMX_J", emx_J},      {"ETR", opt(etr)},     {"CSX_Pa", csx_Pa}, {"CSI_Pa", csi_Pa},
          {"CSB_Pa", csb_Pa},    {"TSX_Pa", tsx_Pa},    {"BTA", bta},       {"BTA_depth_m", opt(btaDepth_m)},
          {"RSP_N", opt(rsp_N)}, {"RMX_N", opt(rmx_N)}, {"JC", caseDamping}};
}

}  // namespace dm
