#pragma once
//! \file MatchDataCsv.h
//! The match of one solution as a CSV table (issue #20): per sample of the matching window the time, the
//! measured and computed top force, the measured and computed Z v, and the measured and computed upward
//! wave WU = (F - Z v)/2 (TravellingWaves.h), in the user's unit system, with the units in the header row.

#include <ostream>
#include <string>
#include <vector>

#include "match/SolutionSignals.h"
#include "units/Units.h"

namespace dm {

//! Writes SolutionSignals as match data CSV; the same table for the GUI's File > Export and the CLI's
//! `match --match-csv`.
class MatchDataCsv {
 public:
  //! The header row in \p system: "t (ms)", "F measured (kN)", "F computed (kN)", "Zv measured (kN)",
  //! "Zv computed (kN)", "WU measured (kN)", "WU computed (kN)" (kip in US customary units).
  [[nodiscard]] static std::vector<std::string> header(units::System system);
  //! The header and one row per sample of \p signals (t after impact). Throws std::invalid_argument when the
  //! histories are not all as long as t.
  static void write(std::ostream& out, const SolutionSignals& signals, units::System system);
  //! write() to \p path atomically (writeFileAtomically): \p path is the whole table or left as it was.
  //! Throws std::runtime_error (with the path) when it cannot be written.
  static void writeFile(const std::string& path, const SolutionSignals& signals, units::System system);
};

}  // namespace dm
