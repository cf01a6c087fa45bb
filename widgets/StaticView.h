#pragma once
//! \file StaticView.h
//! Load-penetration curves: the simulated static load test of a solution (App. A2) and the field load
//! test, with max d_A, the bounds of (3.4) and R_d read from the field test (Ch. III.1, Fig. 3.3).

#include <optional>

#include <Eigen/Core>

#include "statics/CorrelationResult.h"
#include "statics/LoadTestCurve.h"
#include "statics/StaticCurve.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

namespace dm {

//! Load on the horizontal axis, top displacement downwards (settlement positive), as in the thesis.
//! Loads in kN or kip, displacements in mm or in.
class StaticView : public PlotView {
  Q_OBJECT

 public:
  //! Curve ids.
  static const QString kPredicted;     //!< the static analysis of the solution (App. A2)
  static const QString kLoadTest;      //!< the field static load test
  static const QString kPredictedToe;  //!< the same analysis against the toe displacement (issue #18)
  static const QString kUplift;        //!< the simulated uplift test against the top's upward displacement
  static const QString kUpliftToe;     //!< the uplift test against the toe's upward displacement
  //! Marker ids.
  static const QString kMaxDisplacement;  //!< horizontal: max d_A of the blow
  static const QString kLowerBound;       //!< horizontal: (3.4) 1/2 L R_o / EA + q_1
  static const QString kUpperBound;       //!< horizontal: (3.4) L R_o / EA + q_1
  static const QString kRd;               //!< vertical: R_d
  static const QString kRo;               //!< vertical: R_o of the solution

  //! An empty view.
  explicit StaticView(QWidget* parent = nullptr);

  //! Unit system of the axes; redraws what is shown.
  void setUnitSystem(units::System system);
  //! Shows the predicted curve (and R_o = its ultimate load) against the top and, dashed, the toe displacement. Throws
  //! std::invalid_argument if empty.
  void setPredicted(const StaticCurve& curve);
  //! Shows the simulated uplift test (StaticAnalysis::uplift: pull against upward displacement, both drawn
  //! positive, top and toe). Throws std::invalid_argument if empty.
  void setUplift(const StaticCurve& curve);
  //! Shows the field load test. Throws std::invalid_argument if it is invalid.
  void setLoadTest(const LoadTestCurve& test);
  //! Shows max d_A, the (3.4) bounds and R_d (where the load test reaches them).
  void setCorrelation(const CorrelationResult& result);
  //! Removes everything.
  void clear();

 private:
  void redraw();

  units::System m_system = units::System::SI;
  std::optional<StaticCurve> m_predicted;
  std::optional<StaticCurve> m_uplift;
  std::optional<LoadTestCurve> m_loadTest;
  std::optional<CorrelationResult> m_correlation;
};

}  // namespace dm
