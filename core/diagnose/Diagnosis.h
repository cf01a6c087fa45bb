#pragma once
//! \file Diagnosis.h
//! What the discrepancy workflow ("doctor") found for one blow.

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagnose/DisagreementWindow.h"
#include "diagnose/ModelEffects.h"
#include "match/Solution.h"

namespace dm {

//! One screened effect: added to the model, refitted, scored.
struct CandidateResult {
  ModelEffect effect;             //!< with the fitted parameter values (SI)
  double matchQuality = 0.0;      //!< MQ after the refit
  MatchQuality quality;           //!< MQ and E1-E3 after the refit
  double improvement = 0.0;       //!< fraction of the baseline gap removed, 1 - MQ / MQ_baseline
  double roundImprovement = 0.0;  //!< fraction of this round's starting gap removed
  double score = 0.0;             //!< BIC gain over the round's model (> 0 is better)
  bool material = true;           //!< the fitted effect is larger than its negligible range (EffectParameter)
  bool significant = false;       //!< score > minScore, roundImprovement >= minImprovement, material, and the
                                  //!< baseline disagrees somewhere beyond the noise (a window); for a
                                  //!< candidate checked against the zero line, also zeroLineScore and
                                  //!< zeroLineImprovement pass the same limits
  //! BIC gain and gap reduction when the round's model and the candidate both fit the accelerometer
  //! zero-line offset (DiagnoseParams::zeroLineSigmas); NaN: not checked (only significant candidates are).
  double zeroLineScore = std::numeric_limits<double>::quiet_NaN();
  double zeroLineImprovement = std::numeric_limits<double>::quiet_NaN();
  Solution solution;  //!< the refitted soil
};

//! One round: every candidate, ranked by score, and the effect added (if any).
struct DiagnosisRound {
  std::vector<CandidateResult> candidates;
  int chosen = -1;  //!< index into candidates, -1 for none
};

//! Residual in one baseline window, before and after the diagnosis.
struct WindowResidual {
  DisagreementWindow window;
  double meanAbsBefore_N = 0.0;
  double meanAbsAfter_N = 0.0;
};

enum class DiagnosisStatus { Completed, Cancelled };

//! The result of diagnose().
struct Diagnosis {
  DiagnosisStatus status = DiagnosisStatus::Completed;
  Solution baseline;                        //!< method "auto" with the thesis's model
  std::vector<DisagreementWindow> windows;  //!< where the baseline disagrees
  double noiseLevel_N = 0.0;                //!< threshold the smoothed Error Delta curve had to exceed
  std::vector<DiagnosisRound> rounds;
  ModelEffects chosen;              //!< the effects added, in order, with their fitted values
  Solution final;                   //!< the refit with the chosen effects (= baseline for none)
  double effectiveSamples = 0.0;    //!< K_eff of the BIC (samples / residual correlation length)
  double zeroLineBound_mps2 = 0.0;  //!< the zero-line offset the check may fit, +- (0: no check)
  std::vector<WindowResidual> windowResiduals;
  std::string explanation;
  //! Overlay on the matching-window samples: measured, baseline and final computed force (N).
  Eigen::VectorXd t, measuredForce, baselineForce, finalForce;
  [[nodiscard]] double baselineQuality() const { return baseline.quality.quality; }
  [[nodiscard]] double finalQuality() const { return final.quality.quality; }
  [[nodiscard]] double gapReduction() const {
    return baselineQuality() > 0.0 ? 1.0 - finalQuality() / baselineQuality() : 0.0;
  }
};

}  // namespace dm
