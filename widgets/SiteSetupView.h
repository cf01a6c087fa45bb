#pragma once
//! \file SiteSetupView.h
//! Set-up of a pile: R_o, shaft and toe of each test event against the days since the end of drive, with
//! the setup factor R_restrike / R_EOD written on the chart.

#include <string>

#include "site/SetupAnalysis.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

namespace dm {

class SiteSetupView : public PlotView {
  Q_OBJECT

 public:
  //! Curve ids.
  static const QString kCapacity;
  static const QString kShaft;
  static const QString kToe;

  //! An empty chart.
  explicit SiteSetupView(QWidget* parent = nullptr);

  //! Shows \p analysis of pile \p pileName.
  void setAnalysis(const std::string& pileName, SetupAnalysis analysis);
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! "setup factor R_restrike / R_EOD = 1.52 (shaft 1.81)", or what is missing for it.
  [[nodiscard]] QString setupText() const;

 private:
  void redraw();

  std::string m_pileName;
  SetupAnalysis m_analysis{{}};
  units::System m_system = units::System::SI;
};

}  // namespace dm
