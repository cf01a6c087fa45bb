#pragma once
//! \file Project.h
//! A DeltaMatch project: blows (records by reference plus an embedded copy), their markers, solutions
//! and notes, an optional field load test and the display units. Read and written by ProjectFile.

#include <optional>
#include <string>
#include <vector>

#include "match/Solution.h"
#include "project/SiteInfo.h"
#include "record/Conditioning.h"
#include "record/Record.h"
#include "soil/SoilModel.h"
#include "solver/PileSolver.h"
#include "units/Units.h"

namespace dm {

//! A named solution of one blow ("automatic", "thesis routine", "by inspection 1", ...): the full
//! dm::Solution (name, method, soil, S_p, quality, max D, ranges) plus the project's preferred flag.
struct ProjectSolution : Solution {
  bool preferred = false;  //!< the blow's reported solution (at most one per blow)
  //! S_p, the quality and max D are known. False for solutions migrated from schema < 3, which stored
  //! only the soil: the GUI evaluates them again on the blow (simulateSolution) before showing them.
  bool hasResults = true;
};

//! One blow of a project. SI.
struct ProjectBlow {
  std::string recordPath;                  //!< as resolved: absolute, or relative to the working folder
  Record record;                           //!< the record (read from recordPath, else from the embedded copy)
  bool fromEmbeddedCopy = false;           //!< recordPath could not be read; the embedded copy is used
  std::optional<double> impactTime_s;      //!< marker override on the record's own time axis
  std::optional<double> precompression_N;  //!< S_p override
  double timeShift_s = 0.0;                //!< force/velocity shift (ConditioningParams::timeShift_s), since v2
  std::vector<bool> useForceChannel;       //!< force channels averaged (empty = all), markers.use_force_channels
  std::vector<bool> useMotionChannel;      //!< motion channels averaged (empty = all), markers.use_motion_channels
  //! Drift and calibration options (ConditioningParams; the blow's "conditioning" object), since v5.
  ZeroLine zeroLine = ZeroLine::None;
  std::optional<double> finalSet_m;  //!< observed permanent set of the blow
  bool strainZeroAfterBlow = false;
  std::vector<double> forceCalibration;   //!< replay factors per strain channel (empty = 1)
  std::vector<double> motionCalibration;  //!< replay factors per motion channel (empty = 1)
  std::vector<ProjectSolution> solutions;
  std::string notes;
  //! Length of the pile in the soil, m (MatchRequest::embedment_m), since v5; not given: the thesis's soil
  //! elements (no soil on the top element).
  std::optional<double> embedment_m;
  //! The preferred solution, or nullptr when none is marked.
  [[nodiscard]] const ProjectSolution* preferredSolution() const;
  //! Conditioning parameters with the marker overrides.
  [[nodiscard]] ConditioningParams conditioning() const;
};

//! The whole project.
struct Project {
  //! Schema version written by this build. 1: the first schema. 2: markers.time_shift_s (the
  //! force/velocity shift). 3: full solutions (S_p, quality, max D, ranges, preferred flag). 4: the pile
  //! model, of the project (new analyses) and of each solution (v3 solutions were lumped). 5: the blow's
  //! embedment_m (written only when given) and its drift and calibration options ("conditioning", written
  //! when there are any); a v4 blow has neither, so its migration adds nothing. 6: each solution's
  //! soil_top_m (Solution::soilTop_m, written only when given). 7: the project's "site" object (SiteInfo,
  //! written when a field is given). Older files are migrated on reading (ProjectFile).
  static constexpr int kVersion = 7;
  std::string name;
  units::System units = units::System::SI;
  PileModelKind pileModel = PileModelKind::Characteristics;  //!< the pile model of new analyses
  std::string notes;
  SiteInfo site;                            //!< site, pile, test date, operator (the report's title block), since v7
  std::optional<std::string> loadTestPath;  //!< as resolved
  std::vector<ProjectBlow> blows;
};

}  // namespace dm
