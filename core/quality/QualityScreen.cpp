#include "quality/QualityScreen.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "quality/ChannelSignals.h"
#include "record/Conditioning.h"
#include "record/TravellingWaves.h"

namespace dm {

namespace {

using Vec = Eigen::VectorXd;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), format, a, b, c);
  return buf;
}

//! Status of \p value against a "too large is bad" pair.
QualityStatus above(double value, const LimitPair& l) {
  if (!std::isfinite(value)) return QualityStatus::Pass;
  if (value > l.fail) return QualityStatus::Fail;
  if (value > l.warn) return QualityStatus::Warn;
  return QualityStatus::Pass;
}

//! Status of \p value against a "too small is bad" pair.
QualityStatus below(double value, const LimitPair& l) {
  if (!std::isfinite(value)) return QualityStatus::Pass;
  if (value < l.fail) return QualityStatus::Fail;
  if (value < l.warn) return QualityStatus::Warn;
  return QualityStatus::Pass;
}

double limitFor(QualityStatus s, const LimitPair& l) { return s == QualityStatus::Fail ? l.fail : l.warn; }

//! Status of \p value by \p rule against \p l; for LimitRule::Within the bands are centre -+ l.warn and
//! centre -+ l.fail (so a ratio that should be 1 is held against 1 -+ l, not its deviation against l).
QualityStatus statusOf(double value, LimitRule rule, const LimitPair& l, double centre = 0.0) {
  switch (rule) {
    case LimitRule::AtMost:
      return above(value, l);
    case LimitRule::AtLeast:
      return below(value, l);
    case LimitRule::Within:
      if (!std::isfinite(value)) return QualityStatus::Pass;
      if (value < centre - l.fail || value > centre + l.fail) return QualityStatus::Fail;
      if (value < centre - l.warn || value > centre + l.warn) return QualityStatus::Warn;
      return QualityStatus::Pass;
  }
  return QualityStatus::Pass;
}

//! Sets the rule and the limit of \p q (and its band for LimitRule::Within) for its status and value: the
//! fail limit when failed, else the warn limit, as the same kind of number as the value.
void setLimit(QualityCheck& q, LimitRule rule, const LimitPair& l, double centre = 0.0) {
  q.rule = rule;
  const double lim = limitFor(q.status, l);
  if (rule != LimitRule::Within) {
    q.limit = lim;
    return;
  }
  q.bandLow = centre - lim;
  q.bandHigh = centre + lim;
  q.limit = q.value < centre ? q.bandLow : q.bandHigh;
}

//! Judges q.value: its status by \p rule against \p l and the limit that goes with it.
void judge(QualityCheck& q, LimitRule rule, const LimitPair& l, double centre = 0.0) {
  q.status = statusOf(q.value, rule, l, centre);
  setLimit(q, rule, l, centre);
}

QualityCheck notJudged(const std::string& name, const std::string& unit, const std::string& why,
                       LimitRule rule = LimitRule::AtMost) {
  QualityCheck c;
  c.name = name;
  c.value = kNaN;
  c.limit = kNaN;
  c.rule = rule;
  c.unit = unit;
  c.message = why;
  return c;
}

//! First sample index with t >= tt.
int indexAt(const BlowSignals& b, double tt) {
  return static_cast<int>(std::lower_bound(b.t.data(), b.t.data() + b.size(), tt) - b.t.data());
}

//! Centred moving average of odd width w; the ends average what is there.
Vec movingAverage(const Vec& y, int w) {
  const int n = static_cast<int>(y.size());
  const int h = w / 2;
  Vec prefix(n + 1);
  prefix(0) = 0.0;
  for (int i = 0; i < n; ++i) prefix(i + 1) = prefix(i) + y(i);
  Vec out(n);
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - h);
    const int hi = std::min(n, i + h + 1);
    out(i) = (prefix(hi) - prefix(lo)) / (hi - lo);
  }
  return out;
}

//! First time after sample lo at which y reaches level (linear interpolation); NaN if never before hi.
double crossing(const BlowSignals& b, const Vec& y, int lo, int hi, double level) {
  for (int i = std::max(lo, 1); i <= hi; ++i) {
    if (y(i) >= level && y(i - 1) < level) {
      const double w = (level - y(i - 1)) / (y(i) - y(i - 1));
      return b.t(i - 1) + w * (b.t(i) - b.t(i - 1));
    }
  }
  return kNaN;
}

struct Context {
  const Record& record;
  const BlowSignals& blow;
  const ChannelSignals& ch;
  const QualityLimits& lim;
  int n = 0;
  int i0 = 0;        //!< impact sample
  int i2Lc = 0;      //!< impact + 2L/c (clamped)
  int iPeak = 0;     //!< first force peak
  double fmx = 0.0;  //!< max dynamic force after impact, N
  double vmx = 0.0;  //!< max velocity after impact, m/s
};

QualityCheck proportionality(const Context& c) {
  const BlowSignals& b = c.blow;
  const double z = b.impedance_Nspm;
  double sfv = 0.0;
  double svv = 0.0;
  double zvPeak = 0.0;
  for (int i = c.i0; i <= c.iPeak; ++i) {
    const double zv = z * b.velocity(i);
    sfv += b.force(i) * zv;
    svv += zv * zv;
    zvPeak = std::max(zvPeak, zv);
  }
  if (!(svv > 0.0) || !(zvPeak > 0.0) || !(b.force(c.iPeak) > 0.0))
    return notJudged("proportionality", "ratio",
                     "No rise of force and velocity at impact to compare; check the record.", LimitRule::Within);
  const double ratio = sfv / svv;
  // Rise times at half the first peak: a positive shift means the force is late against Z v.
  const double tF = crossing(b, b.force, c.i0, c.iPeak, 0.5 * b.force(c.iPeak));
  Vec zvSig = z * b.velocity;
  const double tV = crossing(b, zvSig, c.i0 > 0 ? c.i0 - 1 : 0, c.iPeak, 0.5 * zvPeak);
  const double shift = (std::isfinite(tF) && std::isfinite(tV)) ? tF - tV : kNaN;
  // F/Zv within 1 -+ l and the shift within -+ l: the value shown is the ratio (or the shift), never a deviation.
  const QualityStatus sRatio = statusOf(ratio, LimitRule::Within, c.lim.proportionalityRatio, 1.0);
  const QualityStatus sShift = statusOf(shift, LimitRule::Within, c.lim.proportionalityShift_s, 0.0);
  QualityCheck q;
  q.name = "proportionality";
  q.faultStart_s = 0.0;
  q.faultEnd_s = b.t(c.iPeak);
  if (sShift > sRatio) {
    q.status = sShift;
    q.value = shift;
    q.unit = "s";
    setLimit(q, LimitRule::Within, c.lim.proportionalityShift_s, 0.0);
    q.message = std::string("Force ") + (shift > 0 ? "lags" : "leads") +
                fmt(" Z v by %.3g ms at impact (F/Zv = %.3f): check the time alignment of the channels and the "
                    "signal conditioner before using the record.",
                    std::fabs(shift) * 1e3, ratio);
    return q;
  }
  q.status = sRatio;
  q.value = ratio;
  q.unit = "ratio";
  setLimit(q, LimitRule::Within, c.lim.proportionalityRatio, 1.0);
  if (sRatio == QualityStatus::Pass) {
    q.message = fmt("F and Z v are proportional at impact (F/Zv = %.3f, shift %.3g ms).", ratio,
                    std::isfinite(shift) ? shift * 1e3 : 0.0);
    q.faultStart_s.reset();
    q.faultEnd_s.reset();
  } else {
    q.message =
        fmt("F/Zv = %.3f at impact, more than %.0f %% from 1: check the strain and accelerometer "
            "calibrations and the pile area, modulus and wave speed entered.",
            ratio, 100.0 * limitFor(sRatio, c.lim.proportionalityRatio));
  }
  return q;
}

QualityCheck forceAgreement(const Context& c) {
  const auto& f = c.ch.force_N;
  if (f.size() < 2)
    return notJudged("force_agreement", "ratio", "Only one strain channel: bending cannot be judged; use two gauges.");
  double worst = 0.0;
  std::size_t wa = 0;
  std::size_t wb = 1;
  int at = c.i0;
  for (std::size_t a = 0; a < f.size(); ++a)
    for (std::size_t bb = a + 1; bb < f.size(); ++bb)
      for (int i = c.i0; i <= c.i2Lc; ++i) {
        const double d = std::fabs(f[a](i) - f[bb](i));
        if (d > worst) {
          worst = d;
          wa = a;
          wb = bb;
          at = i;
        }
      }
  const double ratio = c.fmx > 0.0 ? worst / c.fmx : kNaN;
  const double area = c.blow.pile.segments().front().area_m2;
  const double bendingStress = worst / (2.0 * area);
  QualityCheck q;
  q.name = "force_agreement";
  q.value = ratio;
  judge(q, LimitRule::AtMost, c.lim.forceAgreementRatio);
  q.unit = "ratio";
  if (q.status == QualityStatus::Pass) {
    q.message = fmt("The strain channels agree (largest difference %.1f %% of FMX, bending stress %.3g MPa).",
                    100.0 * ratio, bendingStress * 1e-6);
  } else {
    q.channels = {c.ch.forceNames[wa], c.ch.forceNames[wb]};
    q.faultStart_s = c.blow.t(at);
    q.faultEnd_s = c.blow.t(at);
    q.message =
        fmt("The strain channels differ by %.1f %% of FMX (bending stress %.3g MPa at %.3g ms): check the "
            "hammer and pile alignment and the gauge attachment and calibration.",
            100.0 * ratio, bendingStress * 1e-6, c.blow.t(at) * 1e3);
  }
  return q;
}

QualityCheck motionAgreement(const Context& c) {
  const auto& v = c.ch.velocity_mps;
  if (v.size() < 2)
    return notJudged("motion_agreement", "ratio", "Only one motion channel: its calibration cannot be cross-checked.",
                     LimitRule::Within);
  double worstDev = -1.0;
  double worstRatio = 1.0;
  std::size_t wa = 0;
  std::size_t wb = 1;
  for (std::size_t a = 0; a < v.size(); ++a)
    for (std::size_t bb = a + 1; bb < v.size(); ++bb) {
      double s12 = 0.0;
      double s22 = 0.0;
      for (int i = c.i0; i <= c.i2Lc; ++i) {
        s12 += v[a](i) * v[bb](i);
        s22 += v[bb](i) * v[bb](i);
      }
      const double r = s22 > 0.0 ? s12 / s22 : kNaN;
      if (std::isfinite(r) && std::fabs(r - 1.0) > worstDev) {
        worstDev = std::fabs(r - 1.0);
        worstRatio = r;
        wa = a;
        wb = bb;
      }
    }
  if (worstDev < 0.0)
    return notJudged("motion_agreement", "ratio", "No velocity after impact to compare.", LimitRule::Within);
  QualityCheck q;
  q.name = "motion_agreement";
  q.value = worstRatio;
  judge(q, LimitRule::Within, c.lim.motionAgreementRatio, 1.0);
  q.unit = "ratio";
  const std::string pair = c.ch.motionNames[wa] + "/" + c.ch.motionNames[wb];
  if (q.status == QualityStatus::Pass) {
    q.message = "The accelerometer velocities agree over the first 2L/c (" + pair + fmt(" = %.3f).", worstRatio);
  } else {
    q.channels = {c.ch.motionNames[wa], c.ch.motionNames[wb]};
    q.faultStart_s = 0.0;
    q.faultEnd_s = c.blow.t(c.i2Lc);
    q.message = "The accelerometer velocities disagree over the first 2L/c (" + pair +
                fmt(" = %.3f): check the accelerometer calibrations and mounting bolts; the match will split "
                    "shaft and toe wrongly.",
                    worstRatio);
  }
  return q;
}

QualityCheck velocityDrift(const Context& c, const ScreenOptions& opt) {
  const BlowSignals& b = c.blow;
  const int last = c.n - 1;
  // The mean over the last 4L/c, a whole period of the free pile's rebound, so that a pile ringing about
  // rest averages out; an accelerometer zero shift integrates into a velocity that grows to the end.
  int from = indexAt(b, b.t(last) - 2.0 * b.twoLoverC());
  if (from <= c.i0) from = c.i0 + (last - c.i0) / 2;
  const double vEnd = b.velocity.segment(from, last - from + 1).mean();
  const double ratio = c.vmx > 0.0 ? std::fabs(vEnd) / c.vmx : kNaN;
  const double dfn = b.displacement(last) - b.displacement(c.i0);
  const double dChange = b.displacement(last) - b.displacement(from);
  QualityCheck q;
  q.name = "velocity_drift";
  q.value = ratio;
  judge(q, LimitRule::AtMost, c.lim.endVelocityRatio);
  q.unit = "ratio";
  q.message = fmt("Mean velocity over the last 4L/c %.1f %% of VMX (the displacement changes %.3g mm there)",
                  100.0 * ratio, dChange * 1e3);
  if (opt.finalSet_m) {
    const double setRatio = std::fabs(dfn - *opt.finalSet_m) / std::max(std::fabs(*opt.finalSet_m), 2.5e-3);
    const QualityStatus s = statusOf(setRatio, LimitRule::AtMost, c.lim.finalSetRatio);
    q.message +=
        fmt("; final displacement %.3g mm against an observed set of %.3g mm", dfn * 1e3, *opt.finalSet_m * 1e3);
    if (s > q.status) {
      q.status = s;
      q.value = setRatio;
      setLimit(q, LimitRule::AtMost, c.lim.finalSetRatio);
      q.unit = "ratio (set)";
    }
  }
  if (q.status == QualityStatus::Pass) {
    q.message += ".";
  } else {
    q.faultStart_s = b.t(from);
    q.faultEnd_s = b.t(last);
    q.message +=
        ": an accelerometer zero shift or a loose accelerometer; check the mounting, and do not trust "
        "the displacement or the late part of the match.";
  }
  return q;
}

QualityCheck clipping(const Context& c) {
  QualityCheck q;
  q.name = "clipping";
  q.unit = "samples";
  double worstRun = 0.0;
  double worstStart = 0.0;
  double worstEnd = 0.0;
  std::vector<std::string> clipped;
  const auto scan = [&](const Vec& y, const std::string& name) {
    const double hi = y.maxCoeff();
    const double lo = y.minCoeff();
    const double tol = 1e-9 * std::max(hi - lo, std::numeric_limits<double>::min());
    int best = 0;
    int bestEnd = 0;
    for (const double level : {hi, lo}) {
      int run = 0;
      for (int i = 0; i < y.size(); ++i) {
        run = std::fabs(y(i) - level) <= tol ? run + 1 : 0;
        if (run > best) {
          best = run;
          bestEnd = i;
        }
      }
    }
    if (above(best, c.lim.clippingRun_samples) != QualityStatus::Pass) clipped.push_back(name);
    if (best > worstRun) {
      worstRun = best;
      worstEnd = c.blow.t(bestEnd);
      worstStart = c.blow.t(bestEnd - best + 1);
    }
  };
  for (std::size_t k = 0; k < c.record.force_N.size(); ++k) scan(c.record.force_N[k], c.ch.forceNames[k]);
  for (std::size_t k = 0; k < c.record.motion.size(); ++k) scan(c.record.motion[k], c.ch.motionNames[k]);
  q.value = worstRun;
  judge(q, LimitRule::AtMost, c.lim.clippingRun_samples);
  if (q.status == QualityStatus::Pass) {
    q.message = worstRun <= 1.0 ? std::string("No channel sits at its extreme for more than one sample.")
                                : fmt("No channel sits at its extreme for more than %.0f samples.", worstRun);
  } else {
    q.channels = clipped;
    q.faultStart_s = worstStart;
    q.faultEnd_s = worstEnd;
    std::string names;
    for (const auto& s : clipped) names += (names.empty() ? "" : ", ") + s;
    q.message = names + fmt(" held at the extreme for %.0f samples (%.3g to %.3g ms): the signal is clipped; lower "
                            "the amplifier gain or use a larger accelerometer range; capacity from it is unreliable.",
                            worstRun, worstStart * 1e3, worstEnd * 1e3);
  }
  return q;
}

QualityCheck looseGauge(const Context& c) {
  const auto& f = c.ch.force_N;
  if (f.size() < 2)
    return notJudged("loose_gauge", "ratio", "Only one strain channel: a loose gauge cannot be told from the pile.");
  const BlowSignals& b = c.blow;
  const double rate = 1.0 / b.sampleInterval();
  const int pre = indexAt(b, -0.2e-3);
  if (pre < 10) return notJudged("loose_gauge", "ratio", "Too few samples before impact for the noise floor.");
  // High-pass: the signal minus its centred average over about 1 ms (first null near 1 kHz), so what
  // remains is the ringing above ~1 kHz.
  int w = std::max(3, static_cast<int>(std::lround(rate / 1000.0)));
  if (w % 2 == 0) ++w;
  // The ringing of a loose mount is strongest just after impact: judge the first 2L/c, at most 5 ms.
  const int hi = std::min({c.n - 1, c.i2Lc, indexAt(b, 5.0e-3)});
  const auto hfRms = [&](const Vec& y, int lo, int up) {
    const Vec smooth = movingAverage(y, w);
    double hf = 0.0;
    for (int i = lo; i <= up; ++i) hf += (y(i) - smooth(i)) * (y(i) - smooth(i));
    return std::sqrt(hf / std::max(1, up - lo + 1));
  };
  // A loose gauge rings in one channel only: the difference of two channels carries it. Bending and a
  // calibration error are proportional to the force, so the part of the difference proportional to the
  // mean force is removed first; what rings above the pre-impact noise of the difference remains.
  double worst = 0.0;
  std::string worstName;
  for (std::size_t a = 0; a < f.size(); ++a)
    for (std::size_t bb = a + 1; bb < f.size(); ++bb) {
      const Vec d = f[a] - f[bb];
      const Vec m = 0.5 * (f[a] + f[bb]);
      const double g = m.segment(c.i0, hi - c.i0 + 1).dot(d.segment(c.i0, hi - c.i0 + 1)) /
                       std::max(m.segment(c.i0, hi - c.i0 + 1).squaredNorm(), std::numeric_limits<double>::min());
      const Vec resid = d - g * m;
      // Noise floor from before impact and the last 2L/c (the ringing of a loose gauge has died out by then).
      const int tail = std::max(c.i2Lc + 1, indexAt(b, b.t(c.n - 1) - b.twoLoverC()));
      const double nPre = std::max(1, pre - w);
      const double nTail = std::max(1, c.n - w - tail);
      const double hPre = hfRms(resid, w, pre - 1);
      const double hTail = tail + w < c.n ? hfRms(resid, tail, c.n - 1 - w) : hPre;
      const double noise = std::sqrt((hPre * hPre * nPre + hTail * hTail * nTail) / (nPre + nTail));
      const double ring = hfRms(resid, c.i0, hi);
      const double r = noise > 0.0 ? ring / noise : 0.0;
      if (r > worst) {
        worst = r;
        // The ringing channel is the one with more high-frequency content of its own.
        worstName = hfRms(f[a], c.i0, hi) >= hfRms(f[bb], c.i0, hi) ? c.ch.forceNames[a] : c.ch.forceNames[bb];
      }
    }
  QualityCheck q;
  q.name = "loose_gauge";
  q.value = worst;
  judge(q, LimitRule::AtMost, c.lim.looseGaugeRatio);
  q.unit = "ratio";
  if (q.status == QualityStatus::Pass) {
    q.message = fmt("No strain channel rings on its own (high-frequency difference %.2f times the noise).", worst);
  } else {
    q.channels = {worstName};
    q.faultStart_s = 0.0;
    q.faultEnd_s = b.t(hi);
    q.message = worstName + fmt(" rings on its own (high-frequency difference of the strain channels %.1f times the "
                                "noise): a loose or cracked strain gauge mount; retighten or move the gauge.",
                                worst);
  }
  return q;
}

QualityCheck pretrigger(const Context& c) {
  const BlowSignals& b = c.blow;
  const int end = indexAt(b, -0.2e-3);
  if (end < 10) {
    QualityCheck q = notJudged("pretrigger", "ratio", "");
    q.status = QualityStatus::Warn;
    q.value = end;
    q.limit = 10;
    q.rule = LimitRule::AtLeast;
    q.unit = "samples";
    q.message = fmt("Only %.0f samples before impact: raise the pretrigger so offsets and noise can be checked.", end);
    return q;
  }
  // Noise: scatter about a line fitted before impact (a precompression ramp is not noise).
  double worstNoise = 0.0;
  std::string noiseName;
  const auto noiseOf = [&](const Vec& y, const std::string& name) {
    const Vec tt = b.t.head(end);
    const Vec yy = y.head(end);
    const double tm = tt.mean();
    const double ym = yy.mean();
    const double sxy = ((tt.array() - tm) * (yy.array() - ym)).sum();
    const double sxx = (tt.array() - tm).square().sum();
    const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
    const double sd = std::sqrt(((yy.array() - ym) - slope * (tt.array() - tm)).square().sum() / end);
    const double peak = y.cwiseAbs().maxCoeff();
    const double r = peak > 0.0 ? sd / peak : 0.0;
    if (r > worstNoise) {
      worstNoise = r;
      noiseName = name;
    }
  };
  for (std::size_t k = 0; k < c.record.force_N.size(); ++k) noiseOf(c.record.force_N[k], c.ch.forceNames[k]);
  for (std::size_t k = 0; k < c.record.motion.size(); ++k) noiseOf(c.record.motion[k], c.ch.motionNames[k]);
  // Offsets: strain channels against each other (S_p loads both alike), accelerometers against zero.
  double worstOffset = 0.0;
  std::string offsetName;
  const auto& sp = c.ch.precompression_N;
  for (std::size_t a = 0; a < sp.size(); ++a)
    for (std::size_t bb = a + 1; bb < sp.size(); ++bb) {
      const double r = c.fmx > 0.0 ? std::fabs(sp[a] - sp[bb]) / c.fmx : 0.0;
      if (r > worstOffset) {
        worstOffset = r;
        offsetName = c.ch.forceNames[a] + "/" + c.ch.forceNames[bb];
      }
    }
  if (c.record.motionKind == MotionKind::Acceleration) {
    for (std::size_t k = 0; k < c.record.motion.size(); ++k) {
      const Vec& y = c.record.motion[k];
      const double peak = y.cwiseAbs().maxCoeff();
      const double r = peak > 0.0 ? std::fabs(y.head(end).mean()) / peak : 0.0;
      if (r > worstOffset) {
        worstOffset = r;
        offsetName = c.ch.motionNames[k];
      }
    }
  }
  const QualityStatus sNoise = above(worstNoise, c.lim.pretriggerNoiseRatio);
  const QualityStatus sOffset = above(worstOffset, c.lim.pretriggerOffsetRatio);
  QualityCheck q;
  q.name = "pretrigger";
  q.unit = "ratio";
  q.faultEnd_s = b.t(end - 1);
  q.faultStart_s = b.t(0);
  if (sNoise > sOffset) {
    q.status = sNoise;
    q.value = worstNoise;
    setLimit(q, LimitRule::AtMost, c.lim.pretriggerNoiseRatio);
    q.channels = {noiseName};
    q.message = noiseName + fmt(" is noisy before impact (sd %.1f %% of its peak): check cables, connectors and "
                                "grounding, and keep the gauges away from the hammer's electrical noise.",
                                100.0 * worstNoise);
    return q;
  }
  q.status = sOffset;
  q.value = worstOffset;
  setLimit(q, LimitRule::AtMost, c.lim.pretriggerOffsetRatio);
  if (sOffset == QualityStatus::Pass) {
    q.faultStart_s.reset();
    q.faultEnd_s.reset();
    q.message = fmt("Quiet and balanced before impact (offset %.1f %%, noise %.1f %% of peak).", 100.0 * worstOffset,
                    100.0 * worstNoise);
  } else {
    q.channels = {offsetName};
    q.message = offsetName + fmt(" offset before impact (%.1f %% of peak): a strain gauge or accelerometer did not "
                                 "zero; rebalance the channels before the next blow.",
                                 100.0 * worstOffset);
  }
  return q;
}

QualityCheck sampling(const Context& c) {
  const BlowSignals& b = c.blow;
  // Loggers sample at whole hertz; a time column written as k * dt carries round-off that made 10 kHz read
  // 9999.9999 Hz and warn against the 10 kHz limit. Within 1 ppm the rate is taken as the whole number.
  const double measured = c.record.samplingRate();
  const double whole = std::round(measured);
  const double rate = std::abs(measured - whole) <= 1e-6 * measured ? whole : measured;
  const double per2Lc = rate * b.twoLoverC();
  const double afterLc = b.t(c.n - 1) / b.travelTime_s;
  const QualityStatus sRate = below(rate, c.lim.samplingRate_Hz);
  const QualityStatus sPer = below(per2Lc, c.lim.samplesPerTwoLc);
  const QualityStatus sLen = below(afterLc, c.lim.lengthAfterImpact_Lc);
  QualityCheck q;
  q.name = "sampling";
  if (sLen >= sRate && sLen >= sPer && sLen != QualityStatus::Pass) {
    q.status = sLen;
    q.value = afterLc;
    q.unit = "L/c";
    setLimit(q, LimitRule::AtLeast, c.lim.lengthAfterImpact_Lc);
    // Rounded down: a record 5.999 L/c long must not read "6.00" beside a limit of 6.
    q.message =
        fmt("The record ends %.2f L/c after impact; %.3g L/c are recommended and signal matching needs at "
            "least %.3g L/c: record longer (raise the record length or lower the pretrigger).",
            std::floor(afterLc * 100.0) / 100.0, c.lim.lengthAfterImpact_Lc.warn, c.lim.lengthAfterImpact_Lc.fail);
  } else if (sPer >= sRate && sPer != QualityStatus::Pass) {
    q.status = sPer;
    q.value = per2Lc;
    q.unit = "samples";
    setLimit(q, LimitRule::AtLeast, c.lim.samplesPerTwoLc);
    q.message = fmt("Only %.0f samples per 2L/c: sample faster so the toe reflection is resolved.", per2Lc);
  } else {
    q.status = sRate;
    q.value = rate;
    q.unit = "Hz";
    setLimit(q, LimitRule::AtLeast, c.lim.samplingRate_Hz);
    q.message =
        sRate == QualityStatus::Pass
            ? fmt("Sampling %.3g kHz, %.0f samples per 2L/c, record %.2f L/c after impact.", rate * 1e-3, per2Lc,
                  afterLc)
            : fmt("Sampling at %.3g kHz is too slow for the impact peak: record at 10 kHz or more.", rate * 1e-3);
  }
  return q;
}

QualityCheck waveSpeed(const Context& c) {
  const BlowSignals& b = c.blow;
  const double z = b.impedance_Nspm;
  const double dt = b.sampleInterval();
  const Vec zv = z * b.velocity;
  const Vec wd = waveDown(b.force, zv);
  const Vec wu = waveUp(b.force, zv);
  const double k2L = b.twoLoverC() / dt;
  const int a = c.i0 + static_cast<int>(std::floor(0.6 * k2L));
  const int m0 = c.i0 + static_cast<int>(std::floor(0.8 * k2L));
  const int e = c.i0 + static_cast<int>(std::ceil(1.3 * k2L));
  if (e >= c.n || m0 - a < 3)
    return notJudged("wave_speed", "ratio", "The record does not reach 1.3 x 2L/c after impact: wave speed not judged.",
                     LimitRule::Within);
  // The toe echo of the impact in the upward wave: the largest departure of WU after 0.8 x 2L/c from
  // its trend over 0.6..0.8 x 2L/c (shaft resistance), either sign (a toe that acts free reflects
  // tension first). Its onset is found as the impact is: by dm::detectImpact on the departure, whose trend
  // is already removed, so with a 1 ms baseline (a longer one would bend with the shaft's reflections).
  const Vec tt = b.t.segment(a, m0 - a);
  const Vec yy = wu.segment(a, m0 - a);
  const double tm = tt.mean();
  const double ym = yy.mean();
  const double sxx = (tt.array() - tm).square().sum();
  const double trend = sxx > 0.0 ? ((tt.array() - tm) * (yy.array() - ym)).sum() / sxx : 0.0;
  Vec dep(e - a + 1);
  for (int i = a; i <= e; ++i) dep(i - a) = wu(i) - (ym + trend * (b.t(i) - tm));
  Eigen::Index far = 0;
  dep.tail(e - m0 + 1).cwiseAbs().maxCoeff(&far);
  const int iFar = m0 + static_cast<int>(far);
  const double sign = dep(iFar - a) >= 0.0 ? 1.0 : -1.0;
  const double input = wd.segment(c.i0, c.iPeak - c.i0 + 1).maxCoeff();
  const double clarity = input > 0.0 ? std::fabs(dep(iFar - a)) / input : 0.0;
  double onset = kNaN;
  // Only a tension echo is judged: resistance near the toe (skin or damping) adds compression to WU that
  // cannot be told from an early toe, but only the toe of a pile driving easily (or a crack) reflects
  // tension.
  if (sign < 0.0 && clarity >= c.lim.waveSpeedClarity && iFar - a >= 4) {
    try {
      onset = detectImpact(b.t.segment(a, iFar - a + 1), sign * dep.head(iFar - a + 1), 0.02, 1.0e-3);
    } catch (const std::invalid_argument&) {
      onset = kNaN;
    }
  }
  // An onset before 0.8 x 2L/c lies in the trend window: something above the toe reflects, not judged.
  if (std::isfinite(onset) && onset < b.t(m0)) onset = kNaN;
  if (!std::isfinite(onset)) {
    QualityCheck q = notJudged("wave_speed", "ratio", "", LimitRule::Within);
    q.message = std::string("No clear tension echo of the toe (") + (sign < 0.0 ? "tension" : "compression") +
                fmt(" echo %.2f of the input wave): the wave speed is not judged from the record.", clarity);
    return q;
  }
  const double ratio = onset / b.twoLoverC();
  QualityCheck q;
  q.name = "wave_speed";
  q.value = ratio;
  q.unit = "ratio";
  judge(q, LimitRule::Within, c.lim.waveSpeedRatio, 1.0);
  const double cGiven = b.pile.waveSpeedAtTop();
  if (q.status == QualityStatus::Pass) {
    q.message =
        fmt("The toe reflection starts at %.3f x 2L/c (echo %.2f of the input): the wave speed fits.", ratio, clarity);
  } else {
    q.faultStart_s = std::min(b.twoLoverC(), onset);
    q.faultEnd_s = std::max(b.twoLoverC(), onset);
    q.message = fmt("The toe reflection starts at %.3f x 2L/c (echo %.2f of the input): the wave speed entered ", ratio,
                    clarity) +
                fmt("(%.0f m/s) looks wrong, about %.0f m/s fits; check the pile length and wave speed (and so E and "
                    "EA/c).",
                    cGiven, cGiven / ratio);
  }
  return q;
}

//! The replay calibration factors of the conditioning: the one furthest from 1 against the limit.
QualityCheck calibration(const Context& c, const ScreenOptions& options) {
  QualityCheck q;
  q.name = "calibration";
  q.unit = "factor";
  const ConditioningParams& p = options.conditioning;
  double worst = 1.0;
  std::string worstName;
  std::string applied;
  const auto scan = [&](const std::vector<double>& factors, const std::vector<std::string>& names) {
    for (std::size_t k = 0; k < factors.size() && k < names.size(); ++k) {
      if (factors[k] == 1.0) continue;
      applied += (applied.empty() ? "" : ", ") + names[k] + fmt(" x %.3f", factors[k]);
      if (std::fabs(factors[k] - 1.0) > std::fabs(worst - 1.0)) {
        worst = factors[k];
        worstName = names[k];
      }
    }
  };
  scan(p.forceCalibration, c.ch.forceNames);
  scan(p.motionCalibration, c.ch.motionNames);
  q.value = worst;
  judge(q, LimitRule::Within, c.lim.calibrationFactorDeviation, 1.0);
  if (applied.empty()) {
    q.message = "No replay calibration factors: every channel is used at its recorded calibration.";
  } else if (q.status == QualityStatus::Pass) {
    q.message = "Replay calibration factors " + applied + ", within the transducers' calibration accuracy.";
  } else {
    q.channels = {worstName};
    q.message = "Replay calibration factors " + applied + ": " + worstName +
                fmt(" is corrected by %+.1f %%, more than a calibration accuracy; the result rests on that "
                    "correction: state it in the report and check the transducer's calibration sheet.",
                    100.0 * (worst - 1.0));
  }
  return q;
}

}  // namespace

QualityScreen::QualityScreen(QualityLimits limits) : m_limits(std::move(limits)) { m_limits.validate(); }

QualityReport QualityScreen::screen(const Record& record, const BlowSignals& blow, const ScreenOptions& options) const {
  const ChannelSignals ch = ChannelSignals::of(record, blow, options.conditioning);
  Context c{record, blow, ch, m_limits};
  c.n = blow.size();
  c.i0 = std::min(blow.impactIndex(), c.n - 1);
  c.i2Lc = std::clamp(indexAt(blow, blow.twoLoverC()), c.i0, c.n - 1);
  const int iLc = std::clamp(indexAt(blow, blow.travelTime_s), c.i0, c.n - 1);
  Eigen::Index k = 0;
  blow.force.segment(c.i0, iLc - c.i0 + 1).maxCoeff(&k);
  c.iPeak = c.i0 + static_cast<int>(k);
  c.fmx = blow.force.tail(c.n - c.i0).maxCoeff();
  c.vmx = blow.velocity.tail(c.n - c.i0).maxCoeff();

  QualityReport r;
  r.add(proportionality(c));
  r.add(forceAgreement(c));
  r.add(motionAgreement(c));
  r.add(velocityDrift(c, options));
  r.add(clipping(c));
  r.add(looseGauge(c));
  r.add(pretrigger(c));
  r.add(sampling(c));
  r.add(waveSpeed(c));
  r.add(calibration(c, options));
  return r;
}

void QualityScreen::addMatchChecks(QualityReport& report, const MatchScreenInput& match) const {
  QualityCheck ru;
  ru.name = "ru_over_fmx";
  ru.unit = "ratio";
  ru.value = match.fmx_N > 0.0 ? match.capacity_N / match.fmx_N : kNaN;
  judge(ru, LimitRule::AtMost, m_limits.ruOverFmx);
  if (ru.status == QualityStatus::Pass) {
    ru.message = fmt("R_o / FMX = %.2f is plausible.", ru.value);
  } else if (ru.status == QualityStatus::Warn) {
    ru.message =
        fmt("R_o / FMX = %.2f is unusual (above %.1f): check the data quality and the soil model before "
            "reporting this capacity.",
            ru.value, m_limits.ruOverFmx.warn);
  } else {
    ru.message =
        fmt("R_o / FMX = %.2f is very unlikely (above %.1f): a blow cannot mobilize much more than its "
            "peak force; suspect the data (clipping, calibration) or the model.",
            ru.value, m_limits.ruOverFmx.fail);
  }
  report.add(ru);

  QualityCheck mob;
  mob.name = "mobilization";
  mob.unit = "ratio";
  mob.rule = LimitRule::AtLeast;
  if (!match.maxToeDisplacement_m || !(match.toeQuake_m > 0.0)) {
    mob.value = kNaN;
    mob.limit = kNaN;
    mob.message = "Toe displacement or quake unknown: mobilization not judged.";
  } else {
    mob.value = *match.maxToeDisplacement_m / match.toeQuake_m;
    judge(mob, LimitRule::AtLeast, m_limits.toeMobilization);
    mob.message = mob.status == QualityStatus::Pass
                      ? fmt("The toe moved %.2f times its quake: the toe resistance was mobilized.", mob.value)
                      : fmt("The toe moved only %.2f times its quake: the toe resistance was not fully mobilized, so "
                            "the capacity is a lower bound only; a harder blow or a restrike would show more.",
                            mob.value);
  }
  report.add(mob);
}

}  // namespace dm
