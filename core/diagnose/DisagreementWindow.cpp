#include "diagnose/DisagreementWindow.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dm {

void DisagreementParams::validate() const {
  if (!(smoothing_s > 0.0) || smoothing_s > 0.01) throw std::invalid_argument("smoothing_s must be in (0, 10 ms]");
  if (!(noiseFactor > 0.0) || !std::isfinite(noiseFactor)) throw std::invalid_argument("noiseFactor must be > 0");
  if (!(floorFraction >= 0.0) || floorFraction > 1.0) throw std::invalid_argument("floorFraction must be in [0, 1]");
  if (!(toeHalfWidth_Lc > 0.0) || toeHalfWidth_Lc > 1.0)
    throw std::invalid_argument("toeHalfWidth_Lc must be in (0, 1]");
}

const char* toString(WindowRegion region) {
  switch (region) {
    case WindowRegion::Signals:
      return "signals";
    case WindowRegion::Skin:
      return "skin";
    case WindowRegion::Toe:
      return "toe";
    case WindowRegion::Unloading:
      return "unloading";
  }
  return "unknown";
}

std::string describeRegion(WindowRegion region, double depth_m) {
  std::ostringstream s;
  switch (region) {
    case WindowRegion::Signals:
      return "at impact: the signals (force and velocity proportionality)";
    case WindowRegion::Skin:
      s.precision(1);
      s << std::fixed << "before 2L/c: skin resistance at a depth of about " << depth_m << " m";
      return s.str();
    case WindowRegion::Toe:
      return "around 2L/c: the toe";
    case WindowRegion::Unloading:
      return "after 2L/c: the unloading law";
  }
  return "";
}

std::vector<DisagreementWindow> locateDisagreement(const Eigen::Ref<const Eigen::VectorXd>& t,
                                                   const Eigen::Ref<const Eigen::VectorXd>& measured,
                                                   const Eigen::Ref<const Eigen::VectorXd>& computed,
                                                   const MatchWindows& windows, double length_m, double noise_N,
                                                   const DisagreementParams& params, double* threshold_N) {
  params.validate();
  const Eigen::Index k = t.size();
  if (measured.size() != k || computed.size() != k) throw std::invalid_argument("window arrays differ in size");
  std::vector<DisagreementWindow> out;
  if (k < 3) return out;
  const double dt = (t(k - 1) - t(0)) / static_cast<double>(k - 1);
  const auto half = static_cast<Eigen::Index>(std::max(1.0, std::round(0.5 * params.smoothing_s / dt)));
  const Eigen::VectorXd e = measured - computed;
  // Centred moving average: the noise of the smoothed curve is noise / sqrt(width).
  Eigen::VectorXd s(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::Index a = std::max<Eigen::Index>(0, i - half), b = std::min<Eigen::Index>(k - 1, i + half);
    s(i) = e.segment(a, b - a + 1).mean();
  }
  const double width = static_cast<double>(2 * half + 1);
  const double threshold =
      std::max(params.noiseFactor * noise_N / std::sqrt(width), params.floorFraction * measured.cwiseAbs().maxCoeff());
  if (threshold_N) *threshold_N = threshold;
  // Runs above the threshold; gaps shorter than the smoothing width are bridged, runs shorter dropped.
  std::vector<std::pair<Eigen::Index, Eigen::Index>> runs;
  for (Eigen::Index i = 0; i < k; ++i) {
    if (std::fabs(s(i)) <= threshold) continue;
    if (!runs.empty() && i - runs.back().second <= 2 * half) {
      runs.back().second = i;
    } else {
      runs.emplace_back(i, i);
    }
  }
  const double L_c = windows.travelTime;
  const double t2L = windows.tm + 2.0 * L_c;
  for (const auto& [a, b] : runs) {
    if (b - a + 1 < 2 * half) continue;
    DisagreementWindow w;
    w.from_s = t(a);
    w.to_s = t(b);
    Eigen::Index peak = a;
    s.segment(a, b - a + 1).cwiseAbs().maxCoeff(&peak);
    peak += a;
    w.peak_s = t(peak);
    w.meanError_N = e.segment(a, b - a + 1).mean();
    if (w.peak_s < windows.tm) {
      w.region = WindowRegion::Signals;
    } else if (w.peak_s < t2L - params.toeHalfWidth_Lc * L_c) {
      w.region = WindowRegion::Skin;
      w.depth_m = length_m * (w.peak_s - windows.tm) / (2.0 * L_c);  // x = c (t - t_m) / 2
    } else if (w.peak_s <= t2L + params.toeHalfWidth_Lc * L_c) {
      w.region = WindowRegion::Toe;
    } else {
      w.region = WindowRegion::Unloading;
    }
    w.meaning = describeRegion(w.region, w.depth_m);
    out.push_back(w);
  }
  std::sort(out.begin(), out.end(), [](const DisagreementWindow& x, const DisagreementWindow& y) {
    return std::fabs(x.meanError_N) * (x.to_s - x.from_s) > std::fabs(y.meanError_N) * (y.to_s - y.from_s);
  });
  if (out.size() > 8) out.resize(8);
  return out;
}

}  // namespace dm
