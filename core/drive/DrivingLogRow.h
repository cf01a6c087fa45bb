#pragma once
//! \file DrivingLogRow.h
//! One increment of a driving log: the pile went from fromDepth_m to depth_m at a blow count per 0.25 m.

#include <optional>

namespace dm {

struct DrivingLogRow {
  double fromDepth_m = 0.0;        //!< toe depth where the increment starts
  double depth_m = 0.0;            //!< toe depth where it ends (the depth the log's line gives)
  double blowsPer025m = 0.0;       //!< blow count over the increment, per 0.25 m of penetration
  std::optional<double> stroke_m;  //!< hammer stroke over the increment, when logged

  //! Blows struck over the increment: blowsPer025m (depth_m - fromDepth_m) / 0.25 m.
  [[nodiscard]] double blows() const { return blowsPer025m * (depth_m - fromDepth_m) / 0.25; }
};

}  // namespace dm
