#pragma once
//! \file DisagreementWindow.h
//! A time window where the smoothed Error Delta curve exceeds its noise level, and what it means on the pile.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "match/MatchWindows.h"

namespace dm {

//! Where on the record (and so on the pile) a window lies (Ch. II: a time t after t_m reads depth c(t - t_m)/2).
enum class WindowRegion {
  Signals,   //!< at impact, before t_m: the force/velocity proportionality, the signals
  Skin,      //!< t_m .. t_m + 2L/c: skin resistance at depth c (t - t_m) / 2
  Toe,       //!< around t_m + 2L/c: the toe
  Unloading  //!< later: the unloading law
};

struct DisagreementWindow {
  double from_s = 0.0;  //!< blow time, 0 at impact
  double to_s = 0.0;
  double peak_s = 0.0;  //!< time of the largest |smoothed error|
  WindowRegion region = WindowRegion::Skin;
  double depth_m = 0.0;      //!< for Skin: c (t_peak - t_m) / 2
  double meanError_N = 0.0;  //!< mean of measured - computed force over the window
  std::string meaning;       //!< in words
};

//! Parameters of locateDisagreement(). validate() throws std::invalid_argument.
struct DisagreementParams {
  double smoothing_s = 0.4e-3;    //!< moving-average width of the Error Delta curve
  double noiseFactor = 4.0;       //!< threshold = max(noiseFactor x noise of the smoothed curve, floor)
  double floorFraction = 0.01;    //!< ... floor = floorFraction x max measured force
  double toeHalfWidth_Lc = 0.25;  //!< the toe region is t_m + 2L/c +- this many L/c
  void validate() const;
};

//! Windows where |smoothed (measured - computed)| exceeds the threshold, longest first, at most 8.
//! \p noise_N is the standard deviation of the raw Error Delta noise (e.g. from the record before impact);
//! \p threshold_N receives the threshold used. Throws std::invalid_argument on size mismatch.
std::vector<DisagreementWindow> locateDisagreement(const Eigen::Ref<const Eigen::VectorXd>& t,
                                                   const Eigen::Ref<const Eigen::VectorXd>& measured,
                                                   const Eigen::Ref<const Eigen::VectorXd>& computed,
                                                   const MatchWindows& windows, double length_m, double noise_N,
                                                   const DisagreementParams& params, double* threshold_N = nullptr);

//! "at impact: the signals", "skin at 7.5 m", "the toe (2L/c)", "after unloading: the unloading law".
std::string describeRegion(WindowRegion region, double depth_m);
const char* toString(WindowRegion region);

}  // namespace dm
