#pragma once
//! \file ResultsTableParams.h
//! Options of the standard results table (ResultsTable).

namespace dm {

//! Options of ResultsTable::build. validate() throws std::invalid_argument.
struct ResultsTableParams {
  //! Shaft perimeter, m, for the unit shaft resistance per shaft area; 0: not known (that column is NaN).
  //! The pile model holds areas only, so the perimeter is the user's.
  double perimeter_m = 0.0;
  //! Toe area, m^2, for the toe's unit resistance (end bearing); 0: not known.
  double toeArea_m2 = 0.0;

  //! Both finite and >= 0.
  void validate() const;
};

}  // namespace dm
