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

//! Linear fit of y over [at - guard - window, at - guard] evaluated at \p at, with the fallbacks
//! documented on condition(): wider pre-\p at windows when that one holds fewer than 3 samples.
double preImpactLevel(ConstRef t, ConstRef y, double at, double window, double guard) {
  const int hi = firstAtOrAfter(t, at - guard + 1e-12 * std::fabs(at));
  const int lo = firstAtOrAfter(t, at - guard - window);
  if (hi - lo >= 3) return fitLine(t, y, lo, hi, at).value;
  if (hi >= 3) return fitLine(t, y, 0, hi, at).value;
  const int before = firstAtOrAfter(t, at);
  if (before >= 1) return fitLine(t, y, 0, before, at).value;
  return y(0);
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

double detectImpact(ConstRef time_s, ConstRef force_N, double threshold) {
  const int n = static_cast<int>(time_s.size());
  if (force_N.size() != n) throw std::invalid_argument("detectImpact: force and time sizes differ");
  if (n < 3) throw std::invalid_argument("detectImpact: needs at least 3 samples");
  if (!(threshold > 0.0 && threshold <= 0.05))
    throw std::invalid_argument("impact threshold must be in (0, 0.05], got " + std::to_string(threshold));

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

  // Refinement, iterated 3 times: B(t) = line fitted over `window` before the current onset; t1 =
  // start of the run of samples above B + threshold x (peak - B) that leads to 90 % of the rise; then
  // the least-squares fit of F - B = k max(0, t - t_i)^p over [t1 - window, 10 % of the rise (at
  // least 3 samples past t1)] on a grid of t_i <= t1 and p in [1, 4]. The whole early rise enters the
  // fit, so single-sample noise averages out, and slow starts behind a cushion and helmet (p near 3)
  // are followed back to their origin.
  double onset = time_s(start);
  for (int iter = 0; iter < 3; ++iter) {
    const int hi = firstAtOrAfter(time_s, onset - guard);
    const int lo = firstAtOrAfter(time_s, onset - guard - window);
    const Line base =
        hi - lo >= 2 ? fitLine(time_s, force_N, lo, hi, onset) : Line{force_N.head(std::max(hi, 1)).mean(), 0.0};
    const auto above = [&](int i) { return force_N(i) - (base.value + base.slope * (time_s(i) - onset)); };
    const auto aboveSmooth = [&](int i) { return fs(i) - (base.value + base.slope * (time_s(i) - onset)); };
    const double range = fmax - base.value;
    if (!(range > 0.0))
      throw std::invalid_argument("no impact found: the force peak is not above the pre-impact level");
    int top = start;
    while (top < imax && aboveSmooth(top) < 0.9 * range) ++top;
    int rise = top;
    while (rise > 0 && above(rise - 1) >= threshold * range) --rise;
    if (rise == 0) throw std::invalid_argument("no impact found: the force rise begins at the first sample");
    const double t1 = time_s(rise);
    int upper = rise;
    while (upper < top && aboveSmooth(upper) < 0.1 * range) ++upper;
    upper = std::min(std::max(upper, rise + 3), top);

    const int first = firstAtOrAfter(time_s, t1 - window);
    const int m = upper - first + 1;
    const Vec tt = time_s.segment(first, m);
    Vec y(m);
    for (int i = 0; i < m; ++i) y(i) = above(first + i);
    const double yy = y.squaredNorm();
    // At most 400 onset candidates, at most dt/10 apart.
    const int candidates = std::min(400, static_cast<int>(std::ceil((t1 - tt(0)) / (0.1 * dt))) + 1);
    double bestRss = std::numeric_limits<double>::infinity();
    double best = t1;
    for (int ip = 0; ip <= 12; ++ip) {
      const double p = 1.0 + 0.25 * ip;
      for (int c = 0; c < candidates; ++c) {
        const double t0 = candidates > 1 ? tt(0) + (t1 - tt(0)) * c / (candidates - 1) : t1;
        double sxy = 0.0;
        double sxx = 0.0;
        for (int i = 0; i < m; ++i) {
          if (tt(i) <= t0) continue;
          const double x = std::pow(tt(i) - t0, p);
          sxy += x * y(i);
          sxx += x * x;
        }
        if (!(sxx > 0.0) || !(sxy > 0.0)) continue;
        const double rss = yy - sxy * sxy / sxx;  // with the optimal k = sxy / sxx
        if (rss < bestRss) {
          bestRss = rss;
          best = t0;
        }
      }
    }
    onset = std::clamp(best, time_s(0), t1);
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
  out.precompression_N = params.precompression_N ? *params.precompression_N
                                                 : preImpactLevel(time, force, ti, params.precompressionWindow_s,
                                                                  params.precompressionGuard_s);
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
