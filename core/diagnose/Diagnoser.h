#pragma once
//! \file Diagnoser.h
//! The discrepancy workflow ("doctor"): fit the thesis's model, locate where it disagrees with the
//! measurement, screen the catalogue's effects by refitting each, keep the one whose improvement is
//! significant (a BIC gain), refit, and repeat (at most maxRounds).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "common/Progress.h"
#include "diagnose/Diagnosis.h"
#include "diagnose/DisagreementWindow.h"
#include "record/BlowSignals.h"
#include "units/Units.h"

namespace dm {

//! Options of diagnose(). validate() throws std::invalid_argument.
struct DiagnoseParams {
  int elements = 10;  //!< soil elements of the base model (the thesis's N)
  //! Lumped pile masses at least (ForwardModelParams::minPileMasses), 1.5 x matching's 40: the effects act
  //! where and when each mass yields, drops or closes its gap, and on 40 masses that timing is coarse enough
  //! to bias the refit (damping_drop on data/doctor/drop_conc20: capacity +10 % on 40 masses, -2 % on 60).
  //! The cost grows with the square of the masses (the time step shrinks with them).
  int pileMasses = 60;
  //! The pile model of the base fit, the screening and the refits (the thesis routine's prediction is
  //! lumped, as in matching). pileMasses applies to the lumped model only. Characteristics by default, as
  //! matching: on data/doctor/ (generated lumped at 300 elements, so another model) it names 10 of the 12
  //! hidden effects first with no false positive, as the lumped doctor does on its own model family
  //! (DoctorRecovery, README "The doctor").
  PileModelKind pileModel = PileModelKind::Characteristics;
  //! Characteristics model: cells over L/c at least (characteristicsCellTime); 0: matching's 96. The
  //! doctor refits the model some 200 times per blow, and 48 cells (5 nodes per soil element at N = 10)
  //! keep it within its 10 s budget (DiagnoseBench): on data/doctor/ 48 and 96 cells name the same
  //! effects, and the recovery study of matching found 48 cells no worse for the split (ForwardModel.h).
  double characteristicsCells = 48.0;
  int maxRounds = 3;
  //! A candidate is significant when its BIC gain exceeds minScore ("strong evidence", Kass and Raftery)
  //! and it removes at least minImprovement of the round's gap (MQ).
  double minScore = 10.0;
  double minImprovement = 0.2;
  //! Effects screened; empty: defaultCandidates(). smith_damping is not screened by default: it is a
  //! different damping law with the same unknowns, not an effect added to the thesis's model, and on
  //! records without a hidden effect it removes 20-30 % of the N = 10 discretization gap, so its BIC gain
  //! cannot be told from model resolution. Users screen it by naming it (CLI --candidates). Nor is plug:
  //! only open-ended pipe piles carry one (name it for those).
  std::vector<EffectKind> candidates;
  int fitIterations = 25;    //!< LM iterations per candidate refit
  int scanPoints = 5;        //!< start values per parameter scanned before a refit
  int starts = 3;            //!< best scanned start values refitted briefly (multi-start)
  int startIterations = 6;   //!< LM iterations of each brief refit
  int finalIterations = 40;  //!< LM iterations of the final refit with the chosen effects
  int finalRestarts = 0;     //!< its seeded restarts
  int threads = 0;           //!< candidates refitted in parallel; 0 = hardware concurrency
  //! The winner must stay significant when the round's model and the candidate both fit an accelerometer
  //! zero-line offset within +- zeroLineSigmas standard errors of the conditioning's motion baseline (the
  //! pre-impact mean, App. B): the offset integrates into a velocity drift that soil effects can mimic. 4 as
  //! the noise factor of the disagreement windows; 0 turns the check off.
  double zeroLineSigmas = 4.0;
  DisagreementParams windows;
  units::System units = units::System::SI;  //!< units of the forces in the explanation
  void validate() const;
};

//! The catalogue without smith_damping and plug (see DiagnoseParams::candidates).
std::vector<EffectKind> defaultCandidates();

// The doctor's scoring and decision rules on their own (diagnose() applies them), for tests on hand-made inputs.

//! Correlation length of a residual in samples: 1 + 2 sum of its autocorrelation (about the mean) over the lags
//! 1 .. size/2 - 1, up to the first lag where it is not positive; 1 for a constant residual. The doctor's
//! effective sample count is size / correlationLength.
double residualCorrelationLength(const Eigen::VectorXd& residual);

//! The BIC gain of an effect with \p parameters unknowns (counted as at least 1) whose refit brings the residual
//! sum of squares from \p rss0 to \p rss1 on \p effectiveSamples samples: k ln(rss0 / rss1) - p ln k.
double effectBicGain(double effectiveSamples, double rss0, double rss1, std::size_t parameters);

//! The fraction of a gap (MQ) that a refit removes: 1 - quality / quality0; 0 when quality0 <= 0.
double gapImprovement(double quality0, double quality);

//! The thresholds an effect must clear: BIC gain > minScore and gap improvement >= minImprovement.
bool clearsThresholds(double score, double improvement, const DiagnoseParams& params);

//! A screened candidate is significant when it clears the thresholds, its fitted size is material
//! (ModelEffect::material) and the base model disagrees beyond the noise somewhere (\p disagrees: a
//! disagreement window exists); the zero-line check (clearsThresholds again) comes after.
bool candidateSignificant(double score, double improvement, bool material, bool disagrees,
                          const DiagnoseParams& params);

//! Robust standard deviation (1.4826 x median absolute deviation) of F - Z v before t = -0.2 ms, where both
//! are noise: the Error Delta noise. 0 when fewer than 10 samples precede that time.
double preImpactNoise(const BlowSignals& blow);

//! Runs the workflow on one conditioned blow. Progress: fraction and message; cancellation stops at the next
//! candidate (the status then says Cancelled and the best so far is kept). Throws std::invalid_argument for
//! unusable input (as matchBlow).
//! The diagnosis in words (Diagnosis::explanation), with forces, gaps and depths in \p params.units: the GUI
//! explains again when the user switches units.
std::string explainDiagnosis(const Diagnosis& d, const DiagnoseParams& params);

Diagnosis diagnose(const BlowSignals& blow, const DiagnoseParams& params = {}, const Progress* progress = nullptr);

}  // namespace dm
