#pragma once
//! \file ThesisRoutine.h
//! Method "thesis": the automated prediction routine of App. A3.6, as written: initial prediction
//! (A3.58-A3.67), iteration with the C and E influence matrices (A3.68-A3.73), the criteria E1-E3
//! (A3.74, A3.75) with the shear/damping exchange (A3.76), three damping distributions (A3.77-A3.81)
//! and their least-squares combination (A3.82-A3.87).

#include <array>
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

class ThesisRoutine {
 public:
  ThesisRoutine(const ForwardModel& model, ThesisRoutineParams params = {});
  [[nodiscard]] ThesisResult run(const Progress* progress = nullptr) const;

 private:
  const ForwardModel& m_model;
  ThesisRoutineParams m_params;
};

}  // namespace dm
