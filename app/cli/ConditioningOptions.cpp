#include "ConditioningOptions.h"

#include <stdexcept>

#include "CliCommands.h"
#include "units/Units.h"

namespace dm::cli {

void ConditioningOptions::addTo(CLI::App* cmd) {
  cmd->add_option("--zero-line", m_zeroLine,
                  "acceleration zero-line correction after impact: none (default), velocity_zero_at_end, or "
                  "final_set (needs --set-mm or --set-in)")
      ->check(CLI::IsMember({"none", "velocity_zero_at_end", "final_set"}));
  auto* mm = cmd->add_option("--set-mm", m_setMm, "observed permanent set of the blow, mm");
  auto* in = cmd->add_option("--set-in", m_setIn, "observed permanent set of the blow, in");
  mm->excludes(in);
  cmd->add_flag("--strain-zero-after-blow", m_strainZeroAfterBlow,
                "take the force zero from the record end (hammer off the pile), not from before impact");
  cmd->add_option("--force-calibration", m_forceCalibration,
                  "replay calibration factor per strain channel, e.g. 1.0,0.98 (warned outside 0.97..1.03)")
      ->delimiter(',');
  cmd->add_option("--motion-calibration", m_motionCalibration,
                  "replay calibration factor per motion channel, e.g. 1.02,1.0 (warned outside 0.97..1.03)")
      ->delimiter(',');
}

std::optional<double> ConditioningOptions::finalSet_m() const {
  if (m_setMm) return *m_setMm * 1e-3;
  if (m_setIn) return *m_setIn * units::inch;
  return std::nullopt;
}

ConditioningParams ConditioningOptions::params() const {
  ConditioningParams p;
  p.zeroLine = parseZeroLine(m_zeroLine);
  p.finalSet_m = finalSet_m();
  if (p.finalSet_m && !(*p.finalSet_m >= 0.0)) throw InputError("--set-mm / --set-in must be >= 0");
  p.strainZeroAfterBlow = m_strainZeroAfterBlow;
  p.forceCalibration = m_forceCalibration;
  p.motionCalibration = m_motionCalibration;
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return p;
}

}  // namespace dm::cli
