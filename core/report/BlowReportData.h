#pragma once
//! \file BlowReportData.h
//! Everything the standard figures and the report of one blow show, computed once by the engine:
//! the conditioned blow, its data-quality screening and PDA quantities, the match, the final analysis of
//! the solution, the thesis routine's curves and, with a field load test, R_d (Ch. III.1).

#include <optional>
#include <string>

#include "common/Progress.h"
#include "delta/DeltaCurves.h"
#include "match/BlowMatcher.h"
#include "match/SolutionSignals.h"
#include "match/ThesisRoutine.h"
#include "project/SiteInfo.h"
#include "quality/PdaQuantities.h"
#include "quality/QualityReport.h"
#include "record/BlowSignals.h"
#include "record/Conditioning.h"
#include "record/Record.h"
#include "statics/CorrelationResult.h"
#include "statics/LoadTestCurve.h"

namespace dm {

//! Inputs and results of one blow's report. SI.
struct BlowReportData {
  std::string recordPath;  //!< as given
  Record record;           //!< raw record (name, blow, metadata)
  ConditioningParams conditioning;
  BlowSignals blow;     //!< conditioned
  MeasuredDelta delta;  //!< Measured Delta curve (Ch. II)
  //! The screening of the blow (QualityScreen with the blow's conditioning and observed set, default limits, as
  //! the Data quality dock and `check`) and the post-match checks ru_over_fmx and mobilization of the solution.
  QualityReport quality;
  PdaQuantities pda;  //!< the standard quantities of the blow, RSP and RMX with request.caseDamping
  MatchRequest request;
  MatchReport match;        //!< the result (method of the request)
  SolutionSignals signals;  //!< final analysis of match.solution
  ThesisResult thesis;      //!< the thesis routine on the same blow (Figs. A3.7, A3.8)
  std::optional<LoadTestCurve> loadTest;
  std::optional<CorrelationResult> correlation;  //!< with loadTest
  std::string date;                              //!< ISO date of the analysis, for captions
  //! Site, pile, test date and operator for the title block (the project's; empty: not given). Set by the
  //! caller: the engine does not know the project.
  SiteInfo site;
  std::string notes;  //!< the blow's notes (ProjectBlow::notes), shown under its title when given
};

//! The report data of a blow that is already conditioned and matched (the GUI's current result): re-runs
//! the solution and the thesis routine, screens the blow and computes its PDA quantities and, with
//! \p loadTest, correlates.
BlowReportData completeBlowReport(const Record& record, const std::string& recordPath,
                                  const ConditioningParams& conditioning, const BlowSignals& blow,
                                  const MatchRequest& request, const MatchReport& match,
                                  const std::optional<LoadTestCurve>& loadTest, const std::string& date);

//! Conditions \p record, matches it with \p request, re-runs the solution and the thesis routine and,
//! with \p loadTest, correlates. \p date is put into the captions (the caller's clock, so the engine
//! stays deterministic). Throws std::invalid_argument (or dm::RecordError) for unusable input.
BlowReportData prepareBlowReport(const Record& record, const std::string& recordPath, const MatchRequest& request,
                                 const std::optional<LoadTestCurve>& loadTest, const std::string& date,
                                 const Progress* progress = nullptr);

}  // namespace dm
