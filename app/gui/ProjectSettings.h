#pragma once
//! \file ProjectSettings.h
//! The project-wide settings an edit can change: units, pile model, the field load test.

#include <optional>
#include <string>

#include "solver/PileSolver.h"
#include "statics/LoadTestCurve.h"
#include "units/Units.h"

namespace dm {

//! A snapshot of the settings before and after an edit (SettingsEditCommand).
struct ProjectSettings {
  units::System units = units::System::SI;
  PileModelKind pileModel = PileModelKind::Characteristics;
  std::optional<std::string> loadTestPath;  //!< as read
  std::optional<LoadTestCurve> loadTest;    //!< its curve (read once: undo does not read the file again)
};

}  // namespace dm
