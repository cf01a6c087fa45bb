#pragma once
//! \file Conditioning.h
//! From a raw Record to BlowSignals: average, calibrate, integrate, find impact and S_p (App. B).

#include <optional>
#include <string>
#include <vector>

#include "record/BlowSignals.h"
#include "record/Record.h"

namespace dm {

//! Acceleration zero-line correction after impact (the accelerometer zero shift of field practice, which
//! integrates into a velocity that does not return to zero): a constant acceleration offset s from impact
//! to the record end is removed, chosen so that
//! - VelocityZeroAtEnd: the velocity at the record end is zero (the pile is at rest again);
//! - FinalSet: the displacement at the record end equals the observed set (ConditioningParams::finalSet_m).
enum class ZeroLine { None, VelocityZeroAtEnd, FinalSet };
//! "none", "velocity_zero_at_end", "final_set".
const char* zeroLineName(ZeroLine z);
//! Inverse of zeroLineName(); throws std::invalid_argument naming the accepted values.
ZeroLine parseZeroLine(const std::string& name);

//! Options of the conditioning step. validate() throws std::invalid_argument on bad values.
struct ConditioningParams {
  std::optional<double> impactTime_s;      //!< user override of the impact time (record axis)
  std::optional<double> precompression_N;  //!< user override of S_p
  std::vector<bool> useForceChannel;       //!< per-channel averaging switch (empty = all on)
  std::vector<bool> useMotionChannel;      //!< per-channel averaging switch (empty = all on)
  int smoothWindow = 0;                    //!< SMOOTH moving average width in samples, 0 = off (App. E (f))
  double timeShift_s = 0.0;                //!< force delayed (+) or advanced (-) relative to velocity
  double impactThreshold = 0.02;           //!< fraction of the force rise used to detect impact, (0, 0.05]
  //! Longest pre-impact window of the ramp fit that gives S_p (App. B); shorter where the ramp bends.
  double precompressionWindow_s = 20.0e-3;
  //! The S_p window ends this long before impact, so that the start of the rise is not in it.
  double precompressionGuard_s = 0.2e-3;
  //! The motion baseline is the mean over the record start up to this long before impact.
  double baselineGuard_s = 0.5e-3;
  ZeroLine zeroLine = ZeroLine::None;  //!< acceleration zero-line correction after impact
  std::optional<double> finalSet_m;    //!< observed permanent set of the blow (needed by ZeroLine::FinalSet)
  //! Strain zero offset after the blow: the force zero is the mean force over the last afterBlowWindow_s of
  //! the record (the hammer off the pile), not the pre-impact level; S_p is then the pre-impact level above
  //! that zero. For a strain channel whose zero moved (strain_offset), or a record zeroed under load.
  bool strainZeroAfterBlow = false;
  double afterBlowWindow_s = 2.0e-3;  //!< record-end window of strainZeroAfterBlow
  //! Replay calibration factors per channel, applied before averaging (empty = all 1). The quality screen
  //! warns outside QualityLimits::calibrationFactor (0.97 .. 1.03).
  std::vector<double> forceCalibration;
  std::vector<double> motionCalibration;
  void validate() const;
};

//! Conditions a record. Throws std::invalid_argument when the record cannot be conditioned
//! (no impact found, invalid pile), with a message saying why.
//!
//! Steps: average the selected channels; optional SMOOTH (centred moving average of smoothWindow samples
//! on force and motion; samples closer than half a window to either end are left as they are, App. E (f)
//! with CUT = 1); impact (detectImpact or the override); S_p = the pre-impact force trend at t_i: a line
//! fitted over the samples before t_i - guard, over the longest window up to precompressionWindow_s whose
//! value at t_i agrees with those of all shorter windows (1 ms and up, x 1.5) within 2 standard errors,
//! its slope kept only where it exceeds one standard error (else the window's mean). So S_p is where the ramp has got
//! to at impact, not a window average that holds its lower earlier values or the start of the rise (fewer
//! than 3 samples before t_i - guard: those before t_i, else the first sample); force minus S_p; motion
//! baseline = mean over
//! the samples up to t_i - baselineGuard_s (fewer than 5 there: all samples before t_i; none: 0);
//! acceleration records integrate a -> v -> u by the trapezoid rule from the record start; velocity
//! records give a by central differences (one-sided at the ends) and u by the trapezoid rule;
//! t_m = time of the maximum velocity in [0, 2L/c] after impact (the whole post-impact record if that
//! window holds no sample); optional force shift by linear interpolation (clamped at the ends).
//! Drift and calibration options: each channel times its replay factor before averaging; with
//! strainZeroAfterBlow the force zero comes from the record end; the zero-line correction (ZeroLine) removes
//! a constant acceleration s from impact on, so that v(T) = 0 or u(T) = set, where T is the record end:
//! s = v(T) / (T - t_i), or s = 2 (u(T) - set) / (T - t_i)^2; BlowSignals records s and the force zero.
BlowSignals condition(const Record& record, const ConditioningParams& params = {});

//! Automatic impact detection on the averaged force (record time axis): the onset of the steep rise, i.e.
//! the instant the blow starts to load the gauges (the generator's truth: the ram touching the cushion).
//! A first guess walks back from the half-rise point while the slope exceeds 5 % of the steepest slope.
//! Then, 3 times: B(t) = the pre-impact trend before the onset (the precompression ramp, fitted as for S_p
//! over up to trendWindow_s, so a ramp still rising at impact is extrapolated, not mistaken for the blow); t1 =
//! first sample of the run above B + threshold x (peak - B) that leads to the peak; the onset is the
//! t_i <= t1 of the least-squares fit F - B = a max(0, t - t_i)^p + b max(0, t - t_i)^(p+1), p = 1, 2 or 3,
//! over [t1 - 1 ms, u], u the widest of 10 .. 80 % of the rise whose added samples leave residuals within
//! the noise. p follows a cushion on the pile top (1), a helmet mass (2) and a pile cushion (3).
//! Throws std::invalid_argument if the force has no rise, or the rise begins at the first sample.
//! \p trendWindow_s is the longest window of B (at least 1 ms): a signal already detrended, or one without a
//! ramp, is better served by 1 ms, so that reflections long before the onset do not bend B.
double detectImpact(const Eigen::Ref<const Eigen::VectorXd>& time_s, const Eigen::Ref<const Eigen::VectorXd>& force_N,
                    double threshold = 0.02, double trendWindow_s = 20.0e-3);

}  // namespace dm
