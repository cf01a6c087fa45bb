#pragma once
//! \file BlowMatcher.h
//! One blow, end to end: conditioned signals in; thesis routine and/or optimizer, simplified methods and
//! the static load test simulation out. The CLI, the batch runner and the GUI all go through this.

#include <optional>
#include <string>

#include "common/Progress.h"
#include "diagnose/ModelEffects.h"
#include "match/MatchStatus.h"
#include "match/Optimizer.h"
#include "match/Solution.h"
#include "match/ThesisRoutine.h"
#include "record/BlowSignals.h"
#include "rsa/ResidualAnalysis.h"
#include "simplified/SimplifiedMethods.h"
#include "solver/PileSolver.h"
#include "statics/PileExtrema.h"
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
  //! Simulated uplift test: tension / compression skin resistance (StaticAnalysisParams::tensionRatio).
  double tensionRatio = 1.0;
  //! Model effects added by hand (method auto, no embedment; empty: none). The optimizer then fits the soil
  //! on the model with these effects, held at their values or, with fitEffects, fitted with the soil from
  //! them, and without the capacity/toe/shaft profiles (OptimizerParams::computeRanges is ignored: the
  //! ranges are those of the multi-start spread). The report's solution, final analysis and static curve
  //! are those of that one fit; MatchReport::effects holds the effects as held or fitted.
  ModelEffects effects;
  bool fitEffects = false;  //!< fit the parameters of effects (needs effects)
  //! Residual stress analysis (method auto): the blow starts from the residual state of the soil model itself
  //! (RsaOptions: the blow repeated until the residual forces change by less than the tolerance). The match
  //! holds the residual forces of the last soil and is repeated from its solution, the residual state of the
  //! new soil recomputed, until that state changes by less than the same tolerance (at most rsaMatches
  //! matches after the one without RSA, which is reported beside it). Combines with every option and effect
  //! except residual_force, the one-parameter stand-in for the same locked-in forces. The RSA matches take
  //! optimizer.restarts and free the quakes (5 x the thesis's cap): the residual toe force grows with the toe
  //! quake. Their repeated blows run over the whole record (up to t_m + 20 L/c): condition with the zero line
  //! (ZeroLine::FinalSet) so that the velocity drift does not move the rest state.
  bool rsa = false;
  RsaOptions rsaOptions;
  int rsaMatches = 4;
  //! Residual forces held in the forward model (mesh points; ForwardModelParams::lockedIn_N). Set by RSA.
  Eigen::VectorXd lockedIn_N;
  OptimizerParams optimizer;
  ThesisRoutineParams thesis;
  void validate() const;  //!< throws std::invalid_argument (effect bounds: matchBlow, which knows the pile)
};

//! Simplified-method results (NaN where a method does not apply to the record).
struct PhaseSummary {
  double phaseI_N, phaseII_N, phaseIIA_N, phaseIII_shear_N, phaseIII_maxDamping_N, caseRsp_N;
};

//! Phase I, II, IIA (zero velocity, else minimum velocity), III and the Case RSP with damping \p caseDamping
//! of \p blow, as matchBlow reports them in MatchReport::phases (NaN where a method does not apply).
PhaseSummary simplifiedPhases(const BlowSignals& blow, double caseDamping);

//! What RSA found (MatchRequest::rsa). Forces positive upwards on the pile (skin < 0 holds it down).
struct RsaReport {
  bool converged = false;  //!< the residual state of the final soil and the match's agree within the tolerance
  std::string message;     //!< the criterion and the numbers, or why not
  int matches = 0;         //!< matches with RSA
  RsaResult state;         //!< the residual state of the final soil (mesh points, elements, toe)
  double changeBetweenMatches_N = 0.0;  //!< largest change of a residual force over the last match
  //! Without RSA (the first match) and with it (the reported solution): R_o, toe and shaft.
  double capacityWithout_N = 0.0, toeWithout_N = 0.0, shaftWithout_N = 0.0;
  double capacityWith_N = 0.0, toeWith_N = 0.0, shaftWith_N = 0.0;
  //! The residual toe force over the toe resistance: the doctor's residual_force rho for the same state.
  double rhoEquivalent = 0.0;
};

struct MatchReport {
  MatchMethod method = MatchMethod::Auto;
  Solution solution;
  std::vector<double> elementDepth_m;     //!< lower end of each soil element below the gauges
  std::vector<double> elementTopDepth_m;  //!< upper end: the element's soil acts over [top, lower end]
  PhaseSummary phases{};
  //! Simulated static load test (App. A2) with S_p added (A3.7). Empty without shear, and with an effect
  //! that changes the static response (ModelEffects::changesStatics): the analysis knows the standard
  //! elastic-plastic springs on the nominal pile only.
  StaticCurve staticCurve;
  //! Simulated uplift test (StaticAnalysis::uplift) on the same static skin, S_p share included, with
  //! MatchRequest::tensionRatio; empty whenever staticCurve is, or without skin resistance.
  StaticCurve upliftCurve;
  double tensionRatio = 1.0;  //!< the ratio upliftCurve was computed with
  //! Extrema along the pile over the final analysis (PileExtrema; empty if the analysis kept no histories).
  PileExtrema extrema;
  ModelEffects effects;                 //!< MatchRequest::effects as held or fitted (empty without)
  double maxTopDisplacement_m = 0.0;    //!< from the final analysis
  double finalTopDisplacement_m = 0.0;  //!< top displacement at the end of the final analysis
  int iterations = 0;
  double runtime_s = 0.0;
  MatchStatus status = MatchStatus::ThesisFinished;  //!< the criterion that stopped the matcher
  std::string statusMessage;     //!< how the matcher stopped, in words, with the numbers that decided it
  bool cancelled = false;        //!< status == Cancelled
  std::optional<RsaReport> rsa;  //!< with MatchRequest::rsa
};

//! Matches one blow (with MatchRequest::effects in the model, if any). Throws std::invalid_argument for
//! unusable input, effect values outside their bounds included. Progress: the fraction, a
//! Progress::thesisSnapshot after every analysis of the thesis routine, then (method auto) a
//! Progress::optimizerSnapshot after every accepted optimizer step; cancellation keeps the last complete state.
MatchReport matchBlow(const BlowSignals& blow, const MatchRequest& request, const Progress* progress = nullptr);

}  // namespace dm
