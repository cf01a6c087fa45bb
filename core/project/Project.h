#pragma once
//! \file Project.h
//! A DeltaMatch project: blows (records by reference plus an embedded copy), their markers, solutions
//! and notes, an optional field load test and the display units. Read and written by ProjectFile.

#include <optional>
#include <string>
#include <vector>

#include "record/Conditioning.h"
#include "record/Record.h"
#include "soil/SoilModel.h"
#include "units/Units.h"

namespace dm {

//! A named set of soil parameters of one blow ("auto", "by inspection", ...).
struct ProjectSolution {
  std::string name;
  std::string method;   //!< "auto", "thesis" or "inspection"
  SoilParameters soil;  //!< per element: S0, quake, damping (SI)
};

//! One blow of a project. SI.
struct ProjectBlow {
  std::string recordPath;                  //!< as resolved: absolute, or relative to the working folder
  Record record;                           //!< the record (read from recordPath, else from the embedded copy)
  bool fromEmbeddedCopy = false;           //!< recordPath could not be read; the embedded copy is used
  std::optional<double> impactTime_s;      //!< marker override on the record's own time axis
  std::optional<double> precompression_N;  //!< S_p override
  double timeShift_s = 0.0;                //!< force/velocity shift (ConditioningParams::timeShift_s), since v2
  std::vector<ProjectSolution> solutions;
  std::string notes;
  //! Conditioning parameters with the marker overrides.
  [[nodiscard]] ConditioningParams conditioning() const;
};

//! The whole project.
struct Project {
  //! Schema version written by this build. 1: the first schema. 2: markers.time_shift_s (the
  //! force/velocity shift); version 1 files are migrated on reading (ProjectFile).
  static constexpr int kVersion = 2;
  std::string name;
  units::System units = units::System::SI;
  std::string notes;
  std::optional<std::string> loadTestPath;  //!< as resolved
  std::vector<ProjectBlow> blows;
};

}  // namespace dm
