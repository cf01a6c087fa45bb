#pragma once
//! \file SiteDepthView.h
//! Capacity against depth over the initial drive of a pile (iCAP-like): R_o, shaft and toe of each matched
//! end-of-drive blow against the blow's depth, depth downward, with the pile's required capacity.

#include "site/SiteCapacityProfile.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

namespace dm {

class SiteDepthView : public PlotView {
  Q_OBJECT

 public:
  //! Curve ids.
  static const QString kCapacity;  //!< R_o
  static const QString kShaft;     //!< static shaft resistance
  static const QString kToe;       //!< static toe resistance
  //! Marker id of the required capacity.
  static const QString kRequired;

  //! An empty chart.
  explicit SiteDepthView(QWidget* parent = nullptr);

  //! Shows \p profile (SiteCapacityProfile::of); the title names the pile and the event date.
  void setProfile(SiteCapacityProfile profile);
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  [[nodiscard]] const SiteCapacityProfile& profile() const { return m_profile; }
  //! A chart in a dock (the GUI's Site charts): the title in two lines in the compact font, fewer resistance
  //! labels. Off (the figure of `site chart`) by default.
  void setCompact(bool compact);

 private:
  void redraw();

  SiteCapacityProfile m_profile;
  units::System m_system = units::System::SI;
  bool m_compact = false;
};

}  // namespace dm
