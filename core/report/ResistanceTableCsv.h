#pragma once
//! \file ResistanceTableCsv.h
//! The soil of one solution as a CSV table (issue #20), one row per soil element from the top (thesis
//! numbering, the last is the toe), with the columns of the resistance editor and what the final analysis
//! mobilized: depth of the element's lower end below the gauges, S0 (S_p excluded, A3.7), quake q, damping d,
//! Smith J = d / S0, max_t S_i(t) and max_t |D_i(t)|. In the user's unit system, units in the header row.

#include <ostream>
#include <string>
#include <vector>

#include "match/Solution.h"
#include "match/SolutionSignals.h"
#include "units/Units.h"

namespace dm {

//! Writes a solution's per-element soil as resistance table CSV; the same table for the GUI's File >
//! Export and the CLI's `match --resistance-csv`. (Not the CAPWAP-style results table of R_u and
//! the forces in the pile.)
class ResistanceTableCsv {
 public:
  //! The header row in \p system: "element", "depth (m)", "S0 (kN)", "quake (mm)", "damping d (kN s/m)",
  //! "Smith J (s/m)", "max S (kN)", "max D (kN)" (ft, kip, in, kip s/ft, s/ft in US customary units).
  [[nodiscard]] static std::vector<std::string> header(units::System system);
  //! The header and one row per soil element of \p solution; depth, max S and max D from \p signals (its
  //! final analysis). J is empty where S0 = 0. Throws std::invalid_argument when the two differ in elements.
  static void write(std::ostream& out, const Solution& solution, const SolutionSignals& signals, units::System system);
  //! write() to \p path atomically (writeFileAtomically). Throws std::runtime_error when it cannot be written.
  static void writeFile(const std::string& path, const Solution& solution, const SolutionSignals& signals,
                        units::System system);
};

}  // namespace dm
