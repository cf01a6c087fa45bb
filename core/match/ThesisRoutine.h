#pragma once
//! \file ThesisRoutine.h
//! Method "thesis": the automated prediction routine of App. A3.6, as written: initial prediction
//! (A3.58-A3.67), iteration with the C and E influence matrices (A3.68-A3.73), the criteria E1-E3
//! (A3.74, A3.75) with the shear/damping exchange (A3.76), three damping distributions (A3.77-A3.81)
//! and their least-squares combination (A3.82-A3.87).

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/Progress.h"
#include "match/ForwardModel.h"
#include "match/Solution.h"

namespace dm {

struct ThesisRoutineParams {
  double quakeCap_m = 3.048e-3;  //!< 0.12 in (A3.60 text)
  int maxCycles = 8;             //!< per damping distribution ("terminated after the 8th attempt")
  double smoothing_Lc = 0.08;    //!< moving-average width for Delta curves, in L/c ("time averaging", A3.7)
  void validate() const;         //!< throws std::invalid_argument
};

//! Posted through Progress::thesisSnapshot after every lumped-mass analysis.
struct ThesisSnapshot {
  int distribution = 1;  //!< 1 toe damping, 2 uniform skin damping, 3 one skin damper + toe, 4 combination
  int cycle = 0;
  SoilParameters soil;
  Eigen::VectorXd t;           //!< matching window samples
  Eigen::VectorXd errorDelta;  //!< measured - computed force
  MatchQuality quality;        //!< E1, E2, E3 and limits
};

struct ThesisResult {
  Solution solution;  //!< method "thesis"
  std::array<Solution, 3> distributions;
  std::array<double, 3> combination{1.0, 0.0, 0.0};  //!< a_1, a_2, a_3 after (A3.87)
  int analyses = 0;
  bool cancelled = false;
  std::string log;  //!< what each step decided, for the report
  //! The initial prediction's curves on the matching-window samples t (Fig. A3.7): the Measured Delta
  //! curve as processed (smoothed, early part zeroed, App. A3.7) and the Reduced Delta curve (A3.65).
  Eigen::VectorXd t, measuredDelta, reducedDelta;
  MatchWindows windows;                //!< t_m, t_i and t_f used by the routine
  std::vector<ThesisSnapshot> cycles;  //!< every lumped-mass analysis in order (Fig. A3.8)
};

// The routine's steps on their own (ThesisRoutine::run calls them), for tests on hand-made inputs. Elements are
// 0-based here (element e is the thesis's i = e + 1); t_j = MatchWindows::ti(j + 1).

//! Inputs of the initial prediction (A3.58-A3.67), all on the matching-window samples.
struct ThesisInitialInput {
  Eigen::VectorXd t;             //!< samples, s (0 at impact), increasing
  Eigen::VectorXd delta;         //!< the Measured Delta curve on t as processed (smoothed, early part zeroed), N
  MatchWindows windows;          //!< t_m, L/c and n (t_i = t_m + 2 x_i / c)
  double impedance_Nspm = 0.0;   //!< EA/c
  double shear_N = 0.0;          //!< S_0, the total ultimate shear (Phase III)
  double maxDamping_N = 0.0;     //!< max D, all at the toe (Phase III)
  double quakeCap_m = 3.048e-3;  //!< 0.12 in (A3.60 text)
  std::function<double(double)> topVelocity_mps;    //!< v_A(t), 0 before impact
  std::function<double(double)> topDisplacement_m;  //!< u_A(t), 0 at and before impact
};

//! What the initial prediction gives.
struct ThesisInitialPrediction {
  SoilParameters soil;           //!< S_0,i (A3.66), q_i (A3.60) and the toe damper d_n (A3.67)
  Eigen::VectorXd reducedDelta;  //!< the Reduced Delta curve (A3.65) on t, N
  double toeVelocity_mps = 0.0;  //!< max v_n (A3.58), at least 0.1 max v_A
  double toeQuake_m = 0.0;       //!< q_n (A3.59), before the cap
};

//! The initial prediction (A3.58-A3.67): quakes interpolated between u_A(t_m) and q_n and capped; S_0,i as the
//! successive differences of the Reduced Delta curve at t_i, the top element without soil, the last two averaged
//! (A3.7 example), negative ones 0, then scaled to total shear_N (a safeguard, not in the thesis); d_n from
//! max D and max v_n. Throws std::invalid_argument for sizes that differ, n < 3 or a missing signal.
ThesisInitialPrediction thesisInitialPrediction(const ThesisInitialInput& in);

//! Inputs of the influence matrices: an analysis's element histories.
struct ThesisInfluenceInput {
  MatchWindows windows;                               //!< t_j and x_i / c = (i / n) L/c
  Eigen::VectorXd quake_m;                            //!< q_i (at least 1e-6 m is used)
  Eigen::VectorXd maxVelocity_mps;                    //!< max v_i over the analysis (at least 1e-9 m/s is used)
  std::function<double(int, double)> displacement_m;  //!< u_i(t) of element e at blow time t
  std::function<double(int, double)> velocity_mps;    //!< v_i(t) of element e at blow time t
};

//! The C (A3.68) and E (A3.70) matrices, row j (top-force time t_j), column i (element).
struct ThesisInfluence {
  Eigen::MatrixXd C;
  Eigen::MatrixXd E;
};

//! c_{j,i} = (u*_i(t_j - x_i/c) + u*_i(t_j - (2L - x_i)/c)) / q_i with u* = min(u, q) (A3.68) and
//! e_{j,i} = (v_i(t_j - x_i/c) + v_i(t_j - (2L - x_i)/c)) / max v_i (A3.70). Throws std::invalid_argument for
//! sizes other than n or a missing history.
ThesisInfluence thesisInfluenceMatrices(const ThesisInfluenceInput& in);

//! What one cycle corrects (text after A3.75): the skin shear while |E1| > CR1 and that still reduces |E1|,
//! else the toe shear while |E2| > CR2, else the damping/shear exchange by E3 (A3.76).
enum class ThesisCorrectionKind { SkinShear, ToeShear, DampingExchange };
//! The correction a cycle with \p quality makes; \p e1Stalled once the skin correction no longer reduces |E1|.
ThesisCorrectionKind thesisCorrectionKind(const MatchQuality& quality, bool e1Stalled);

//! Delta S_0,i (A3.73) from the reduced Error Delta curve Delta_e(t_j) - e_{j,n} Delta D (A3.72), on the
//! smoothed Error Delta at t_1..t_n (\p errorDeltaAtT_N) and the toe column e_{j,n} of E; 0 for the top element,
//! the last two averaged as in the initial prediction. Throws std::invalid_argument for sizes that differ, n < 3.
Eigen::VectorXd thesisShearCorrection(const Eigen::VectorXd& errorDeltaAtT_N, const Eigen::VectorXd& toeInfluence,
                                      double dampingDeficit_N);

//! One cycle's correction after an analysis.
struct ThesisCorrectionInput {
  MatchQuality quality;             //!< E1-E3 and their limits of the analysis
  bool e1Stalled = false;           //!< the skin correction no longer reduces |E1|
  double actualDamping_N = 0.0;     //!< max D^a, the sum of the element damping maxima of the analysis
  Eigen::VectorXd errorDeltaAtT_N;  //!< SkinShear only: the smoothed Error Delta at t_1..t_n
  Eigen::VectorXd toeInfluence;     //!< SkinShear only: e_{j,n}, j = 1..n
};

//! Applies the correction thesisCorrectionKind() picks to \p soil and the wanted max D \p targetDamping_N:
//! SkinShear adds Delta S_0,i (A3.72, A3.73, negative results 0); ToeShear adds E2/2 to the toe shear; both
//! scale the dampers to the target (the A3.7 example: d_n 10.3 x 65/70). DampingExchange moves E3/2 from the
//! damping target to the toe shear (A3.76) and scales the dampers to the new target. Returns the kind applied.
ThesisCorrectionKind thesisCorrectionCycle(SoilParameters& soil, double& targetDamping_N,
                                           const ThesisCorrectionInput& in);

class ThesisRoutine {
 public:
  ThesisRoutine(const ForwardModel& model, ThesisRoutineParams params = {});
  [[nodiscard]] ThesisResult run(const Progress* progress = nullptr) const;
  //! The initial prediction's curves only, as run() records them (t, measuredDelta, reducedDelta, windows; no
  //! analysis, so solution and cycles stay empty): the Delta view draws these without running the routine.
  [[nodiscard]] ThesisResult initialCurves() const;

 private:
  const ForwardModel& m_model;
  ThesisRoutineParams m_params;
};

}  // namespace dm
