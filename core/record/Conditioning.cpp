#include "record/Conditioning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dm {

namespace {

using Vec = Eigen::VectorXd;
using ConstRef = const Eigen::Ref<const Eigen::VectorXd>&;

// The shortest pre-impact trend window tried.
constexpr double kMinTrendWindow_s = 1.0e-3;

void requireFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be finite");
}

//! Index of the first sample with time >= tt.
int firstAtOrAfter(ConstRef t, double tt) {
  return static_cast<int>(std::lower_bound(t.data(), t.data() + t.size(), tt) - t.data());
}

//! Least-squares line through samples [lo, hi): value at \p at and slope; needs hi - lo >= 1
//! (one sample gives a flat line).
struct Line {
  double value = 0.0;
  double slope = 0.0;
};
Line fitLine(ConstRef t, ConstRef y, int lo, int hi, double at) {
  const int n = hi - lo;
  if (n == 1) return {y(lo), 0.0};
  const double tm = t.segment(lo, n).mean();
  const double ym = y.segment(lo, n).mean();
  double sxy = 0.0;
  double sxx = 0.0;
  for (int i = lo; i < hi; ++i) {
    sxy += (t(i) - tm) * (y(i) - ym);
    sxx += (t(i) - tm) * (t(i) - tm);
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  return {ym + slope * (at - tm), slope};
}

//! Noise sd of y over samples [lo, hi) from its first differences: sqrt(mean square / 2). A slow trend
//! barely changes first differences, so this is the noise of the gauges even on a precompression ramp.
//! 0 with fewer than 3 samples.
double noiseSd(ConstRef y, int lo, int hi) {
  if (hi - lo < 3) return 0.0;
  double sum = 0.0;
  for (int i = lo + 1; i < hi; ++i) sum += (y(i) - y(i - 1)) * (y(i) - y(i - 1));
  return std::sqrt(sum / (2.0 * (hi - lo - 1)));
}

//! The force trend before impact (the precompression ramp): a line through samples [lo, hi), its value
//! at `at` and its slope.
struct Trend {
  double value = 0.0;
  double slope = 0.0;
  double at = 0.0;
  int lo = 0;
  int hi = 0;
  double sd = 0.0;  //!< residual sd of the fit (the noise)
  [[nodiscard]] double operator()(double t) const { return value + slope * (t - at); }
};

//! Standard error, in units of the noise sd, of a line through samples [lo, hi) evaluated at \p at.
double lineError(ConstRef t, int lo, int hi, double at) {
  const int n = hi - lo;
  const double tm = t.segment(lo, n).mean();
  const double sxx = (t.segment(lo, n).array() - tm).square().sum();
  return std::sqrt(1.0 / n + (sxx > 0.0 ? (at - tm) * (at - tm) / sxx : 0.0));
}

//! The trend of y before sample \p hi (exclusive), evaluated at \p at >= t(hi - 1): lines fitted over
//! windows ending at hi that grow by 1.5 x from minWindow (at least 10 samples) up to maxWindow or the
//! record start; the longest window whose value at \p at agrees with that of every shorter window within
//! 2 standard errors (the intersection-of-confidence-intervals rule, noise sd from noiseSd) is used, and
//! its slope only where it exceeds one standard error, else the window's mean. A straight ramp is followed
//! over the whole window, where the noise averages out most; a curved one, or the foot of a ramp that
//! starts inside the record, ends the window before its bias shows. Fewer than 3 samples before hi: the
//! mean of what there is (the first sample at worst).
Trend preImpactTrend(ConstRef t, ConstRef y, int hi, double at, double minWindow, double maxWindow) {
  constexpr double kIci = 2.0;
  Trend best;
  best.at = at;
  if (hi < 3) {
    const int n = std::max(hi, 1);
    best.value = y.head(n).mean();
    best.hi = n;
    return best;
  }
  const double sigma = noiseSd(y, 0, hi);
  const double dt = (t(hi - 1) - t(0)) / std::max(hi - 1, 1);
  double window = std::max(minWindow, 9.5 * dt);
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  int lastLo = hi;
  for (;;) {
    const int lo = std::max(0, firstAtOrAfter(t, t(hi - 1) - window - 1e-9 * window));
    if (hi - lo >= 3 && lo != lastLo) {
      const Line line = fitLine(t, y, lo, hi, at);
      const double e = kIci * sigma * lineError(t, lo, hi, at);
      lower = std::max(lower, line.value - e);
      upper = std::min(upper, line.value + e);
      if (lower > upper && best.hi > 0) break;  // this window disagrees with a shorter one
      best = {line.value, line.slope, at, lo, hi, 0.0};
      lastLo = lo;
    }
    if (lo == 0 || window >= maxWindow) break;
    window = std::min(1.5 * window, maxWindow);
  }
  // A slope below one standard error (where it would lower the adjusted R^2) is dropped: the window's
  // mean has half the error of the line's end on a flat ramp end (cycloidal), and on a sloped ramp the
  // slope is kept unless the noise hides it, so little bias is traded for it.
  if (best.hi - best.lo > 2 && sigma > 0.0) {
    const int n = best.hi - best.lo;
    const double tm = t.segment(best.lo, n).mean();
    const double sxx = (t.segment(best.lo, n).array() - tm).square().sum();
    const double slopeT = std::fabs(best.slope) * std::sqrt(sxx) / sigma;
    if (slopeT < 1.0) {
      best.value = y.segment(best.lo, n).mean();
      best.slope = 0.0;
    }
  }
  if (best.hi - best.lo > 2) {
    double rss = 0.0;
    for (int i = best.lo; i < best.hi; ++i) rss += (y(i) - best(t(i))) * (y(i) - best(t(i)));
    best.sd = std::sqrt(rss / (best.hi - best.lo - 2));
  }
  return best;
}

//! Centred moving average of odd width w (SMOOTH, App. E (f), CUT = 1: the ends stay as they are).
Vec smooth(const Vec& y, int w) {
  if (w <= 1 || y.size() < w) return y;
  const int n = static_cast<int>(y.size());
  const int h = w / 2;
  Vec out = y;
  double sum = y.head(w).sum();
  for (int j = h; j + h < n; ++j) {
    out(j) = sum / w;
    if (j + h + 1 < n) sum += y(j + h + 1) - y(j - h);
  }
  return out;
}

//! The selected channels, each times its replay factor (none given: 1), averaged.
Vec average(const std::vector<Vec>& channels, const std::vector<bool>& use, const std::vector<double>& factors,
            const char* what) {
  if (!use.empty() && use.size() != channels.size()) {
    throw std::invalid_argument(std::string(what) + " channel switches: " + std::to_string(use.size()) + " given for " +
                                std::to_string(channels.size()) + " channels");
  }
  if (!factors.empty() && factors.size() != channels.size()) {
    throw std::invalid_argument(std::string(what) + " calibration factors: " + std::to_string(factors.size()) +
                                " given for " + std::to_string(channels.size()) + " channels");
  }
  Vec sum = Vec::Zero(channels.front().size());
  int count = 0;
  for (size_t k = 0; k < channels.size(); ++k) {
    if (!use.empty() && !use[k]) continue;
    if (factors.empty() || factors[k] == 1.0) {
      sum += channels[k];
    } else {
      sum += factors[k] * channels[k];
    }
    ++count;
  }
  if (count == 0) throw std::invalid_argument(std::string("no ") + what + " channel selected");
  return sum / count;
}

Vec trapezoid(ConstRef t, const Vec& y) {
  Vec out(y.size());
  out(0) = 0.0;
  for (Eigen::Index i = 1; i < y.size(); ++i) out(i) = out(i - 1) + 0.5 * (y(i) + y(i - 1)) * (t(i) - t(i - 1));
  return out;
}

Vec derivative(ConstRef t, const Vec& y) {
  const Eigen::Index n = y.size();
  Vec out(n);
  out(0) = (y(1) - y(0)) / (t(1) - t(0));
  out(n - 1) = (y(n - 1) - y(n - 2)) / (t(n - 1) - t(n - 2));
  for (Eigen::Index i = 1; i + 1 < n; ++i) out(i) = (y(i + 1) - y(i - 1)) / (t(i + 1) - t(i - 1));
  return out;
}

//! y(t - shift), linear interpolation, clamped at the ends.
Vec shifted(ConstRef t, const Vec& y, double shift) {
  const int n = static_cast<int>(t.size());
  Vec out(n);
  for (int i = 0; i < n; ++i) {
    const double tt = t(i) - shift;
    if (tt <= t(0)) {
      out(i) = y(0);
    } else if (tt >= t(n - 1)) {
      out(i) = y(n - 1);
    } else {
      const int hi = static_cast<int>(std::upper_bound(t.data(), t.data() + n, tt) - t.data());
      const double w = (tt - t(hi - 1)) / (t(hi) - t(hi - 1));
      out(i) = y(hi - 1) + w * (y(hi) - y(hi - 1));
    }
  }
  return out;
}

//! Mean of y over the samples with t >= t_end - window (at least the last 3 samples, or all).
double endMean(ConstRef t, ConstRef y, double window) {
  const int n = static_cast<int>(t.size());
  int lo = firstAtOrAfter(t, t(n - 1) - window);
  lo = std::min(lo, std::max(0, n - 3));
  return y.segment(lo, n - lo).mean();
}

//! The onset of a rise: y = a tau^p + b tau^(p+1) with tau = max(0, t - t0) and a > 0 (b = 0 where the
//! two terms cannot be told apart or a would not be positive), least squares over the samples (t, y), on
//! a grid of t0 in [t(0), tLatest] at most dt/10 apart (at most 400) and p = 1, 2, 3. The exponent is
//! that of the driving system at the gauges: 1 for a cushion on the gauged pile top, 2 with a mass
//! (helmet) between, 3 for cushion, helmet and pile cushion; the second term follows the bend of the rise
//! above its start, so that far more of the rise than its first samples near the noise tells p.
struct OnsetFit {
  bool valid = false;
  double onset = 0.0;
  double rss = std::numeric_limits<double>::infinity();
  int p = 0;
};
OnsetFit fitOnset(const Vec& t, const Vec& y, double tLatest, double dt) {
  const auto m = static_cast<int>(t.size());
  const double yy = y.squaredNorm();
  const int candidates = std::min(400, static_cast<int>(std::ceil((tLatest - t(0)) / (0.1 * dt))) + 1);
  const double scale = std::max(tLatest - t(0), dt);  // tau in units of the grid span keeps the sums well scaled
  OnsetFit best;
  for (int p = 1; p <= 3; ++p) {
    for (int c = 0; c < candidates; ++c) {
      const double t0 = candidates > 1 ? t(0) + (tLatest - t(0)) * c / (candidates - 1) : tLatest;
      double s11 = 0.0;
      double s12 = 0.0;
      double s22 = 0.0;
      double b1 = 0.0;
      double b2 = 0.0;
      for (int i = 0; i < m; ++i) {
        if (t(i) <= t0) continue;
        const double tau = (t(i) - t0) / scale;
        double x1 = tau;
        for (int k = 1; k < p; ++k) x1 *= tau;
        const double x2 = x1 * tau;
        s11 += x1 * x1;
        s12 += x1 * x2;
        s22 += x2 * x2;
        b1 += x1 * y(i);
        b2 += x2 * y(i);
      }
      if (!(s11 > 0.0) || !(b1 > 0.0)) continue;
      double rss = yy - b1 * b1 / s11;  // the first term alone, with its optimal a = b1 / s11
      const double det = s11 * s22 - s12 * s12;
      if (det > 1e-9 * s11 * s22) {
        const double a = (b1 * s22 - b2 * s12) / det;
        const double b = (s11 * b2 - s12 * b1) / det;
        if (a > 0.0) rss = yy - (a * b1 + b * b2);
      }
      if (rss < best.rss) best = {true, t0, rss, p};
    }
  }
  return best;
}

}  // namespace

const char* zeroLineName(ZeroLine z) {
  switch (z) {
    case ZeroLine::None:
      return "none";
    case ZeroLine::VelocityZeroAtEnd:
      return "velocity_zero_at_end";
    case ZeroLine::FinalSet:
      return "final_set";
  }
  return "none";
}

ZeroLine parseZeroLine(const std::string& name) {
  for (ZeroLine z : {ZeroLine::None, ZeroLine::VelocityZeroAtEnd, ZeroLine::FinalSet})
    if (name == zeroLineName(z)) return z;
  throw std::invalid_argument("zero-line correction '" + name +
                              "' is not one of none, velocity_zero_at_end, final_set");
}

void ConditioningParams::validate() const {
  if (impactTime_s) requireFinite(*impactTime_s, "impact time override");
  if (precompression_N) requireFinite(*precompression_N, "precompression override");
  if (smoothWindow < 0 || (smoothWindow > 0 && smoothWindow % 2 == 0))
    throw std::invalid_argument("smoothing window must be 0 (off) or an odd number of samples, got " +
                                std::to_string(smoothWindow));
  requireFinite(timeShift_s, "time shift");
  if (!(impactThreshold > 0.0 && impactThreshold <= 0.05))
    throw std::invalid_argument("impact threshold must be in (0, 0.05], got " + std::to_string(impactThreshold));
  if (!(precompressionWindow_s > 0.0) || !std::isfinite(precompressionWindow_s))
    throw std::invalid_argument("precompression window must be positive");
  if (!(precompressionGuard_s >= 0.0) || !std::isfinite(precompressionGuard_s))
    throw std::invalid_argument("precompression guard must be >= 0");
  if (!(baselineGuard_s >= 0.0) || !std::isfinite(baselineGuard_s))
    throw std::invalid_argument("baseline guard must be >= 0");
  if (finalSet_m) requireFinite(*finalSet_m, "final set");
  if (zeroLine == ZeroLine::FinalSet && !finalSet_m)
    throw std::invalid_argument("the zero-line correction 'final_set' needs the observed final set");
  if (!(afterBlowWindow_s > 0.0) || !std::isfinite(afterBlowWindow_s))
    throw std::invalid_argument("after-blow window must be positive");
  for (const std::vector<double>* f : {&forceCalibration, &motionCalibration})
    for (double x : *f)
      if (!(x > 0.0) || !std::isfinite(x))
        throw std::invalid_argument("calibration factors must be finite and positive, got " + std::to_string(x));
}

double detectImpact(ConstRef time_s, ConstRef force_N, double threshold, double trendWindow_s) {
  const int n = static_cast<int>(time_s.size());
  if (force_N.size() != n) throw std::invalid_argument("detectImpact: force and time sizes differ");
  if (n < 3) throw std::invalid_argument("detectImpact: needs at least 3 samples");
  if (!(threshold > 0.0 && threshold <= 0.05))
    throw std::invalid_argument("impact threshold must be in (0, 0.05], got " + std::to_string(threshold));
  if (!(trendWindow_s > 0.0) || !std::isfinite(trendWindow_s))
    throw std::invalid_argument("impact trend window must be positive");

  // A 5-point average tames sample noise in slopes and levels that only locate the rise; the onset
  // fit uses the raw force, because at 10 kHz a fast rise spans only a few samples.
  const Vec fs = smooth(Vec(force_N), n >= 5 ? 5 : 1);
  Eigen::Index imax = 0;
  const double fmax = fs.maxCoeff(&imax);
  const double fmin = fs.head(imax + 1).minCoeff();
  if (imax == 0 || !(fmax > fmin))
    throw std::invalid_argument("no impact found: the force does not rise above its initial level");

  const double dt = (time_s(n - 1) - time_s(0)) / (n - 1);
  const double window = std::max(1.0e-3, 10.0 * dt);
  const double guard = 0.05e-3;

  // First guess of the onset: walk back from the half-rise point while the force still climbs at
  // more than 5 % of the steepest slope of the rise; a slow precompression ramp stops the walk.
  int half = 0;
  while (fs(half) < fmin + 0.5 * (fmax - fmin)) ++half;
  if (half == 0) throw std::invalid_argument("no impact found: the force rise begins at the first sample");
  const auto slope = [&](int j) {
    const int lo = std::max(j - 1, 0);
    const int hi = std::min(j + 1, n - 1);
    return (fs(hi) - fs(lo)) / (time_s(hi) - time_s(lo));
  };
  double steepest = 0.0;
  for (int j = half; j <= imax; ++j) steepest = std::max(steepest, slope(j));
  int start = half;
  while (start > 0 && slope(start) > 0.05 * steepest) --start;
  if (start == 0) throw std::invalid_argument("no impact found: the force rise begins at the first sample");

  // Refinement, iterated 3 times: B(t) = the pre-impact trend (preImpactTrend) before the current onset;
  // t1 = start of the run of samples above B + threshold x (peak - B) that leads to 90 % of the rise;
  // then fitOnset on F - B over [t1 - window, u] for u = 10 % .. 80 % of the rise, and the onset of the
  // widest u whose fit leaves residuals within the noise. The whole early rise enters the fit, so
  // single-sample noise averages out and the start's exponent is told by the shape, not by the few
  // samples near the noise.
  double onset = time_s(start);
  for (int iter = 0; iter < 3; ++iter) {
    const int hi = firstAtOrAfter(time_s, onset - guard);
    const Trend base = preImpactTrend(time_s, force_N, hi, onset, window, std::max(window, trendWindow_s));
    const double sigma = base.sd;
    const auto above = [&](int i) { return force_N(i) - base(time_s(i)); };
    const auto aboveSmooth = [&](int i) { return fs(i) - base(time_s(i)); };
    const double range = fmax - base.value;
    if (!(range > 0.0))
      throw std::invalid_argument("no impact found: the force peak is not above the pre-impact level");
    int top = start;
    while (top < imax && aboveSmooth(top) < 0.9 * range) ++top;
    int rise = top;
    while (rise > 0 && above(rise - 1) >= threshold * range) --rise;
    if (rise == 0) throw std::invalid_argument("no impact found: the force rise begins at the first sample");
    const double t1 = time_s(rise);
    const int first = firstAtOrAfter(time_s, t1 - window);

    OnsetFit chosen;
    int chosenSamples = 0;
    int upper = rise;
    for (const double fraction : {0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8}) {
      const int last = upper;
      while (upper < top && aboveSmooth(upper) < fraction * range) ++upper;
      upper = std::min(std::max(upper, rise + 3), top);
      if (upper == last && chosen.valid) continue;
      const int m = upper - first + 1;
      Vec y(m);
      for (int i = 0; i < m; ++i) y(i) = above(first + i);
      const OnsetFit fit = fitOnset(time_s.segment(first, m), y, t1, dt);
      if (!fit.valid) continue;
      // The samples the wider fit adds must leave residuals within the noise: the growth of the residual
      // sum of squares below its mean + 3 sd for that many samples of noise (chi^2); else the rise has
      // bent away from the start's model and the narrower fit stands.
      const double added = m - chosenSamples;
      if (chosen.valid &&
          !(sigma > 0.0 && fit.rss - chosen.rss <= sigma * sigma * (added + 3.0 * std::sqrt(2.0 * added))))
        break;
      chosen = fit;
      chosenSamples = m;
    }
    if (!chosen.valid) break;
    onset = std::clamp(chosen.onset, time_s(0), t1);
  }
  return onset;
}

BlowSignals condition(const Record& record, const ConditioningParams& params) {
  params.validate();
  record.validate();
  const Vec& time = record.time_s;
  const int n = record.sampleCount();

  Vec force =
      smooth(average(record.force_N, params.useForceChannel, params.forceCalibration, "force"), params.smoothWindow);
  const Vec motion =
      smooth(average(record.motion, params.useMotionChannel, params.motionCalibration, "motion"), params.smoothWindow);

  BlowSignals out;
  out.pile = record.pile;
  out.impedance_Nspm = record.pile.impedanceAtTop();
  out.travelTime_s = record.pile.travelTime();
  out.timeShift_s = params.timeShift_s;

  if (params.impactTime_s) {
    if (*params.impactTime_s < time(0) || *params.impactTime_s >= time(n - 1)) {
      throw std::invalid_argument("impact time override " + std::to_string(*params.impactTime_s) +
                                  " s is outside the record (" + std::to_string(time(0)) + " .. " +
                                  std::to_string(time(n - 1)) + " s)");
    }
    out.impactTime_s = *params.impactTime_s;
  } else {
    out.impactTime_s = detectImpact(time, force, params.impactThreshold);
  }
  const double ti = out.impactTime_s;

  // Strain zero after the blow: the hammer is off the pile at the record end, so that is the force zero.
  if (params.strainZeroAfterBlow) {
    out.forceZero_N = endMean(time, force, params.afterBlowWindow_s);
    force.array() -= out.forceZero_N;
  }
  // App. B: S_p is applied "statically" before impact; the dynamic record is what remains.
  if (params.precompression_N) {
    out.precompression_N = *params.precompression_N;
  } else {
    int hi = firstAtOrAfter(time, ti - params.precompressionGuard_s + 1e-12 * std::fabs(ti));
    if (hi < 3) hi = firstAtOrAfter(time, ti);
    out.precompression_N = preImpactTrend(time, force, hi, ti, kMinTrendWindow_s, params.precompressionWindow_s).value;
  }
  force.array() -= out.precompression_N;

  // Motion baseline: a zero-line offset integrates into a velocity drift (App. B), so remove it.
  int baseEnd = firstAtOrAfter(time, ti - params.baselineGuard_s);
  if (baseEnd < 5) baseEnd = firstAtOrAfter(time, ti);
  const double baseline = baseEnd > 0 ? motion.head(baseEnd).mean() : 0.0;
  const Vec corrected = motion.array() - baseline;

  if (record.motionKind == MotionKind::Acceleration) {
    out.acceleration = corrected;
    out.velocity = trapezoid(time, out.acceleration);
  } else {
    out.velocity = corrected;
    out.acceleration = derivative(time, out.velocity);
  }
  out.displacement = trapezoid(time, out.velocity);
  if (params.zeroLine != ZeroLine::None) {
    // The unit step at impact and its discrete integrals (the same trapezoid rule), so that the corrected
    // record meets its end condition exactly: v - s H1 = 0, or u - s H2 = set, over the record-end window.
    Vec step(n);
    for (int i = 0; i < n; ++i) step(i) = time(i) >= ti ? 1.0 : 0.0;
    const Vec h1 = trapezoid(time, step);
    const Vec h2 = trapezoid(time, h1);
    const double w = params.afterBlowWindow_s;
    const double s = params.zeroLine == ZeroLine::VelocityZeroAtEnd
                         ? endMean(time, out.velocity, w) / endMean(time, h1, w)
                         : (endMean(time, out.displacement, w) - *params.finalSet_m) / endMean(time, h2, w);
    if (!std::isfinite(s)) throw std::invalid_argument("zero-line correction: the record has no samples after impact");
    out.zeroLineShift_mps2 = s;
    out.velocity -= s * h1;
    out.displacement -= s * h2;
    out.acceleration = record.motionKind == MotionKind::Acceleration ? Vec(out.acceleration - s * step)
                                                                     : derivative(time, out.velocity);
  }

  out.t = time.array() - ti;
  out.force = params.timeShift_s != 0.0 ? shifted(out.t, force, params.timeShift_s) : force;

  const int i0 = out.impactIndex();
  if (i0 >= n) throw std::invalid_argument("no samples after the impact time");
  int i1 = firstAtOrAfter(out.t, out.twoLoverC() * (1.0 + 1e-12));
  if (i1 <= i0) i1 = n;
  Eigen::Index k = 0;
  out.velocity.segment(i0, i1 - i0).maxCoeff(&k);
  out.tMaxVelocity_s = out.t(i0 + static_cast<int>(k));
  return out;
}

}  // namespace dm
