#pragma once
//! \file ProjectReportData.h
//! The project report (issue #20): every blow, or the selected ones, each with its chosen solution analysed
//! again, plus the project's name, site data and notes for the one title block and the summary table.
//! One rule for the GUI (File → Export project report) and the CLI (report --project-report).

#include <optional>
#include <string>
#include <vector>

#include "common/Progress.h"
#include "project/Project.h"
#include "report/BlowReportData.h"
#include "statics/LoadTestCurve.h"

namespace dm {

//! Inputs and results of a project report. SI.
struct ProjectReportData {
  std::string name;   //!< Project::name
  std::string notes;  //!< Project::notes
  SiteInfo site;
  std::string date;                   //!< ISO date of the report
  std::vector<BlowReportData> blows;  //!< the reported blows, in project order, each with its chosen solution
  std::vector<int> blowIndex;         //!< the 0-based project index of each reported blow
  std::vector<int> unmatched;         //!< selected blows without a solution (listed, not reported)
};

//! The solution a report shows for \p blow: the preferred one, else the last one added; nullptr without
//! solutions.
[[nodiscard]] const ProjectSolution* chosenSolution(const ProjectBlow& blow);

//! Conditions each blow of \p blows (0-based indices into project.blows, in any order, duplicates ignored;
//! empty: every blow) with its markers and analyses its chosen solution again (solutionReport), with the
//! project's site data and each blow's notes. Blows without a solution go to unmatched. Throws
//! std::invalid_argument for an index out of range or a blow that cannot be conditioned.
[[nodiscard]] ProjectReportData prepareProjectReport(const Project& project, std::vector<int> blows,
                                                     const std::optional<LoadTestCurve>& loadTest,
                                                     const std::string& date, const Progress* progress = nullptr);

}  // namespace dm
