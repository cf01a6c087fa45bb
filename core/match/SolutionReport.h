#pragma once
//! \file SolutionReport.h
//! What a match report holds beyond the solution (element depths, the simplified methods, the final
//! analysis's top displacement, the S_p share and the simulated static load test, A2 and A3.7), for any
//! solution: one matchBlow just found, or one stored in a project or edited by inspection, so that the
//! PDF report, the static view and R_d describe the solution the engineer chose (issue #20).

#include "match/BlowMatcher.h"
#include "statics/ResultsTable.h"

namespace dm {

class ForwardModel;

//! Completes \p report, whose solution was found with \p model on \p blow: the solution's pile model and
//! soil top, the element depths, the simplified methods with \p caseDamping, the top displacement of the
//! final analysis, and where the soil carries shear the S_p share (the elastic load test under P = S_p,
//! A2) and the static curve with it (A3.7). matchBlow's own last step: one rule for found and stored
//! solutions.
//! Also the uplift curve with \p tensionRatio, the extrema along the pile and the final top displacement.
void completeMatchReport(const ForwardModel& model, const BlowSignals& blow, double caseDamping, MatchReport& report,
                         double tensionRatio = 1.0);

//! The report of \p solution on \p blow, analysed again as it was found (forwardParamsOf): method
//! \p method, no iterations, the status message saying it was not matched again. Throws
//! std::invalid_argument as ForwardModel does.
MatchReport solutionReport(const BlowSignals& blow, const Solution& solution, MatchMethod method,
                           double caseDamping = kDefaultCaseDamping, double tensionRatio = 1.0);

//! The standard results table of \p report's solution (ResultsTable): its element ranges, the record's Z,
//! the final analysis's top displacements; the toe area from \p blow's pile where \p params gives none.
ResultsTable resultsTableOf(const MatchReport& report, const BlowSignals& blow, ResultsTableParams params = {});

}  // namespace dm
