#pragma once
//! \file CorrelationView.h
//! Predicted against measured capacity with the best-fit line and its +-sigma lines (thesis
//! Figs. 3.50-3.52, equations (3.5) and (3.6)).

#include <optional>

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include "stats/LinearRegression.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

namespace dm {

//! Scatter of (x_i, y_i) forces with the line y = m x + b (3.5), the band lines
//! y = (m + sigma_m) x + (b + sigma_b) and y = (m - sigma_m) x + (b - sigma_b) (3.6) and the 45-degree
//! line y = x. statisticsText() gives m, b, their sigmas, r and n (for the title). Forces in kN (SI) or
//! kip (US).
class CorrelationView : public PlotView {
  Q_OBJECT

 public:
  //! Curve ids.
  static const QString kPoints;  //!< the data points
  static const QString kFit;     //!< y = m x + b
  static const QString kUpper;   //!< y = (m + sigma_m) x + (b + sigma_b)
  static const QString kLower;   //!< y = (m - sigma_m) x + (b - sigma_b)
  static const QString kEqual;   //!< y = x

  //! An empty view.
  explicit CorrelationView(QWidget* parent = nullptr);

  //! Shows the points (x_N, y_N in N) and their fit. \p xName, \p yName name the axes ("R_o
  //! predicted", "R_d load test"); \p denominator picks the sigma formula (LinearRegression). Throws
  //! std::invalid_argument when the fit cannot be made (see LinearRegression).
  void setData(const Eigen::Ref<const Eigen::VectorXd>& x_N, const Eigen::Ref<const Eigen::VectorXd>& y_N,
               const QString& xName, const QString& yName, units::System system = units::System::SI,
               LinearRegression::Denominator denominator = LinearRegression::Denominator::NMinus2);
  //! The fit of the data shown, empty before setData().
  [[nodiscard]] const std::optional<LinearRegression>& fit() const { return m_fit; }
  //! "m = 0.949 +- 0.078, b = -11.8 +- 11.8 kip, r = 0.944, n = 20" for a title; empty before setData().
  [[nodiscard]] QString statisticsText() const;

 private:
  std::optional<LinearRegression> m_fit;
  QString m_unitName;
  double m_unit = 1.0;
};

}  // namespace dm
