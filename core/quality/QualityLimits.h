#pragma once
//! \file QualityLimits.h
//! Warn and fail limits of the data-quality checks, with documented defaults (README "Data-quality
//! limits" gives the source of each), loadable from and savable to JSON.

#include <string>

#include <nlohmann/json.hpp>

namespace dm {

//! One limit pair. For "too large" quantities warn <= fail; for "too small" ones (sampling) warn >= fail.
struct LimitPair {
  double warn = 0.0;
  double fail = 0.0;
};

//! All limits, SI. JSON keys are the member names in snake case, each {"warn": .., "fail": ..}.
struct QualityLimits {
  //! |F / (Z v) - 1| over the rise to the first peak (ASTM D4945: F and Z v proportional at impact).
  LimitPair proportionalityRatio{0.10, 0.20};
  //! |time shift| between F and Z v at half the rise, s.
  LimitPair proportionalityShift_s{0.10e-3, 0.25e-3};
  //! max |F1 - F2| / FMX over the first 2L/c (bending or one strain gauge off).
  LimitPair forceAgreementRatio{0.10, 0.30};
  //! |v1 / v2 - 1| over the first 2L/c (accelerometer calibration or mounting).
  LimitPair motionAgreementRatio{0.07, 0.15};
  //! |mean velocity over the last 4L/c| / VMX (an accelerometer zero shift integrates into a drift;
  //! a pile ringing about rest averages out).
  LimitPair endVelocityRatio{0.30, 0.50};
  //! |DFN - final set| / max(final set, 2.5 mm), only when a final set is given.
  LimitPair finalSetRatio{0.5, 1.0};
  //! Longest run of samples at a channel's extreme (saturated converter or amplifier).
  LimitPair clippingRun_samples{3.0, 6.0};
  //! High-frequency part of the difference of two strain channels (after removing the part proportional
  //! to the force) in the first 2L/c (at most 5 ms) over its noise before impact and in the last 2L/c.
  LimitPair looseGaugeRatio{1.6, 3.0};
  //! Pre-impact offset: force channels against each other / FMX, accelerometer mean / its peak.
  LimitPair pretriggerOffsetRatio{0.03, 0.10};
  //! Pre-impact noise: standard deviation / the channel's peak.
  LimitPair pretriggerNoiseRatio{0.02, 0.05};
  //! Sampling rate, Hz (too small is bad: warn >= fail).
  LimitPair samplingRate_Hz{10000.0, 5000.0};
  //! Samples per 2L/c (too few is bad).
  LimitPair samplesPerTwoLc{40.0, 20.0};
  //! Record length after impact in L/c units (matching needs 4 L/c; too short is bad).
  LimitPair lengthAfterImpact_Lc{6.0, 4.0};
  //! |measured toe reflection time / (2L/c) - 1|.
  LimitPair waveSpeedRatio{0.05, 0.10};
  //! Smallest toe echo (departure of WU from its trend) as a fraction of the input wave peak for the
  //! wave-speed check to judge at all (a "clear reflection").
  double waveSpeedClarity = 0.15;
  //! |replay calibration factor - 1| of any channel (ConditioningParams::forceCalibration and
  //! motionCalibration): a factor outside 0.97 .. 1.03 is a correction larger than a transducer's stated
  //! calibration accuracy, so the result rests on the user's correction.
  LimitPair calibrationFactorDeviation{0.03, 0.25};
  //! R_o / FMX after a match (vendor guidance: > 1.3 unusual, > 1.6 very unlikely).
  LimitPair ruOverFmx{1.3, 1.6};
  //! Max toe displacement / toe quake after a match (too small is bad: below 1 the toe did not move
  //! past its quake and the capacity is a lower bound).
  LimitPair toeMobilization{1.0, 0.0};

  //! Throws std::invalid_argument naming the first bad limit (non-finite, negative, warn and fail in
  //! the wrong order).
  void validate() const;
  [[nodiscard]] nlohmann::json toJson() const;
  //! Reads the keys present in \p j over the defaults; unknown keys are errors. Validates.
  static QualityLimits fromJson(const nlohmann::json& j);
  //! fromJson() of a file; errors name the file.
  static QualityLimits fromFile(const std::string& path);
  void saveFile(const std::string& path) const;
};

}  // namespace dm
