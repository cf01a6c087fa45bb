#pragma once
// The drift and calibration options of conditioning (issue #15, 4), shared by the commands that condition a
// record (match, check, batch): the acceleration zero-line correction, the strain zero after the blow and
// the per-channel replay calibration factors. The rules themselves are in core (record/Conditioning.h).

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "record/Conditioning.h"

namespace dm::cli {

class ConditioningOptions {
 public:
  //! Adds --zero-line, --set-mm / --set-in, --strain-zero-after-blow, --force-calibration and
  //! --motion-calibration to \p cmd.
  void addTo(CLI::App* cmd);
  //! The parameters; throws InputError on inconsistent options (final_set without a set).
  [[nodiscard]] ConditioningParams params() const;
  //! The observed set in m, when given (also the velocity_drift check's final set).
  [[nodiscard]] std::optional<double> finalSet_m() const;

 private:
  std::string m_zeroLine = "none";
  std::optional<double> m_setMm;
  std::optional<double> m_setIn;
  bool m_strainZeroAfterBlow = false;
  std::vector<double> m_forceCalibration;
  std::vector<double> m_motionCalibration;
};

}  // namespace dm::cli
