#pragma once
//! \file DrivingLogReader.h
//! Reads a driving log CSV (README "Site files"): a header naming the columns, then one row per depth.
//!
//! Columns (any order, more columns are ignored; '#' lines and blank lines are skipped):
//! depth_m or depth_ft (toe depth below grade at the end of the increment, increasing), blows_per_0.25m or
//! blows_per_ft (blows over the increment ending at that depth), and optionally stroke_m or stroke_ft.
//! The first row's increment is one counting unit long (0.25 m for blows_per_0.25m, 1 ft for
//! blows_per_ft); every other row's starts at the depth of the row before.

#include <istream>
#include <string>

#include "drive/DrivingLog.h"

namespace dm {

class DrivingLogReader {
 public:
  static constexpr long kMaxLineLength = 1 << 16;  //!< longer lines are rejected
  static constexpr long kMaxRows = 100000;         //!< a log of more rows is not a driving log

  //! Throws dm::RecordError naming \p path, the line and the problem.
  [[nodiscard]] static DrivingLog readFile(const std::string& path);
  //! As readFile(); \p src names the input in errors.
  [[nodiscard]] static DrivingLog read(std::istream& in, const std::string& src);
};

}  // namespace dm
