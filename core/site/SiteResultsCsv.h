#pragma once
//! \file SiteResultsCsv.h
//! The site's results as one CSV row per pile and test event, with columns in the order of the Iowa PILOT
//! and FHWA DFLTD load-test databases' dynamic-test tables (README "Site files"):
//! pile, event, date, blow, depth, capacity, shaft, toe, J_s, J_t, Q_s, Q_t, MQ, data_quality.
//! The unit is in each header name (depth_m / depth_ft, capacity_kN / capacity_kip, J_s_s/m / J_s_s/ft,
//! Q_s_mm / Q_s_in); an event without a result, or a value that does not apply, leaves its cells empty.

#include <ostream>
#include <string>
#include <vector>

#include "site/SiteEventResult.h"
#include "units/Units.h"

namespace dm {

class SiteResultsCsv {
 public:
  //! The header names in \p system, in column order.
  [[nodiscard]] static std::vector<std::string> columns(units::System system);
  //! Writes the header and one row per event of \p events (12 significant digits).
  static void write(std::ostream& out, const std::vector<SiteEventResult>& events, units::System system);
};

}  // namespace dm
