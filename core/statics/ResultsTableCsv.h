#pragma once
//! \file ResultsTableCsv.h
//! The results table as CSV for a spreadsheet (`deltamatch-cli match --results-csv`, the GUI's export).

#include <ostream>
#include <string>

#include "statics/ResultsTable.h"
#include "units/Units.h"

namespace dm {

//! Writes \p table in \p system's display units (DisplayUnit): a header row naming each column with its
//! unit in brackets, "element [-],depth_top [m],depth [m],Ru [kN],force_in_pile [kN],sum_Ru [kN],
//! unit_resistance [kN/m],unit_resistance [kPa],smith_damping [s/m],quake [mm],damping [kN s/m]", one row
//! per soil element (the toe's element column is "toe N"), then an empty line and the totals as
//! "quantity,value,unit" rows (R_u, R_s, R_b, J_s, J_t, J_c shaft/toe/total, Q_s, Q_t, the maximum and final
//! displacement). Values that do not apply are empty cells. Plain ASCII, "." decimal point, no quoting needed.
void writeResultsTableCsv(std::ostream& out, const ResultsTable& table, units::System system);

//! The same written atomically to \p path (AtomicFile). Throws std::runtime_error when it cannot be written.
void writeResultsTableCsvFile(const std::string& path, const ResultsTable& table, units::System system);

}  // namespace dm
