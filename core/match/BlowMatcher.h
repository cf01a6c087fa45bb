#pragma once
//! \file BlowMatcher.h
//! One blow, end to end: conditioned signals in; thesis routine and/or optimizer, simplified methods and
//! the static load test simulation out. The CLI, the batch runner and the GUI all go through this.

#include <optional>
#include <string>

#include "common/Progress.h"
#include "match/MatchStatus.h"
#include "match/Optimizer.h"
#include "match/Solution.h"
#include "match/ThesisRoutine.h"
#include "record/BlowSignals.h"
#include "simplified/SimplifiedMethods.h"
#include "solver/PileSolver.h"
#include "statics/StaticCurve.h"

namespace dm {

enum class MatchMethod { Auto, Thesis };
MatchMethod parseMatchMethod(const std::string& text);  //!< "auto" or "thesis"; throws std::invalid_argument
const char* toString(MatchMethod m);

struct MatchRequest {
  MatchMethod method = MatchMethod::Auto;
  int elements = 10;  //!< soil elements (the thesis's N)
  //! The pile model of the optimizer and of the final analysis (auto). The thesis routine always works on
  //! the lumped-mass model the thesis prescribes for its C and E matrices (App. A1, A3.58-A3.87), and so
  //! does the final analysis of method thesis.
  PileModelKind pileModel = PileModelKind::Characteristics;
  //! Lumped pile masses at least, for the lumped model of method auto (ForwardModelParams::minPileMasses;
  //! 0 = its default, 40). 40 masses still move resistance from the shaft to the toe by numerical dispersion
  //! (recovery study: mean toe error +10.6 % at 40, +4.2 % at 160 masses); the cost of a forward run grows
  //! with the square of the masses. The thesis routine keeps its own 40 masses whatever this says.
  int lumpedPileMasses = 0;
  //! Length of the pile in the soil, m (method auto). Not given: the soil elements of the thesis (the top
  //! element carries none, A3.6). Given: the soil starts L - embedment below the gauges; each element's soil
  //! acts over the embedded part of its range, and the top element carries soil where the embedment reaches
  //! into it (a pile whose skin friction starts at the gauges: embedment >= L). The thesis routine that
  //! gives auto its start keeps its own rule.
  std::optional<double> embedment_m;
  std::optional<SoilParameters> start;       //!< warm start (e.g. the previous blow's solution); auto only
  double caseDamping = kDefaultCaseDamping;  //!< J_c for the Case RSP reported with the phases
  OptimizerParams optimizer;
  ThesisRoutineParams thesis;
  void validate() const;
};

//! Simplified-method results (NaN where a method does not apply to the record).
struct PhaseSummary {
  double phaseI_N, phaseII_N, phaseIIA_N, phaseIII_shear_N, phaseIII_maxDamping_N, caseRsp_N;
};

//! Phase I, II, IIA (zero velocity, else minimum velocity), III and the Case RSP with damping \p caseDamping
//! of \p blow, as matchBlow reports them in MatchReport::phases (NaN where a method does not apply).
PhaseSummary simplifiedPhases(const BlowSignals& blow, double caseDamping);

struct MatchReport {
  MatchMethod method = MatchMethod::Auto;
  Solution solution;
  std::vector<double> elementDepth_m;     //!< lower end of each soil element below the gauges
  std::vector<double> elementTopDepth_m;  //!< upper end: the element's soil acts over [top, lower end]
  PhaseSummary phases{};
  StaticCurve staticCurve;            //!< simulated static load test (App. A2) with S_p added (A3.7)
  double maxTopDisplacement_m = 0.0;  //!< from the final analysis
  int iterations = 0;
  double runtime_s = 0.0;
  MatchStatus status = MatchStatus::ThesisFinished;  //!< the criterion that stopped the matcher
  std::string statusMessage;  //!< how the matcher stopped, in words, with the numbers that decided it
  bool cancelled = false;     //!< status == Cancelled
};

//! Matches one blow. Throws std::invalid_argument for unusable input. Progress: the fraction, a
//! Progress::thesisSnapshot after every analysis of the thesis routine, then (method auto) a
//! Progress::optimizerSnapshot after every accepted optimizer step; cancellation keeps the last complete state.
MatchReport matchBlow(const BlowSignals& blow, const MatchRequest& request, const Progress* progress = nullptr);

}  // namespace dm
