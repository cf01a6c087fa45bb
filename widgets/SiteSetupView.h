#pragma once
//! \file SiteSetupView.h
//! Set-up of a pile: R_o, shaft and toe of each test event against the days since the end of drive, with
//! the setup factor R_restrike / R_EOD written on the chart.

#include <optional>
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
  //! Marker id of the required capacity.
  static const QString kRequired;

  //! An empty chart.
  explicit SiteSetupView(QWidget* parent = nullptr);

  //! Shows \p analysis of pile \p pileName, with its required capacity \p required_N as a level line (none
  //! when empty).
  void setAnalysis(const std::string& pileName, SetupAnalysis analysis,
                   std::optional<double> required_N = std::nullopt);
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! A chart in a dock (the GUI's Site charts): the title in the compact font. Off by default.
  void setCompact(bool compact);
  //! "setup factor R_restrike / R_EOD = 1.52 (shaft 1.81)", or what is missing for it.
  [[nodiscard]] QString setupText() const;

 private:
  void redraw();
  //! setupText() without the ratio's name ("setup factor 1.52 (shaft 1.81)"), for the compact title.
  [[nodiscard]] QString compactSetupText() const;

  std::string m_pileName;
  SetupAnalysis m_analysis{{}};
  std::optional<double> m_requiredCapacity;  //!< N
  units::System m_system = units::System::SI;
  bool m_compact = false;
};

}  // namespace dm
