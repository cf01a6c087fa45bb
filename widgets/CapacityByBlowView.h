#pragma once
//! \file CapacityByBlowView.h
//! Capacity by blow (issue §9): R_o of each blow's preferred solution with its capacity range, and the
//! shown blow marked. The data logic is that of the standard figure StandardFigure::CapacityByBlow.

#include <vector>

#include "units/Units.h"
#include "widgets/BlowListModel.h"
#include "widgets/PlotView.h"

namespace dm {

//! Blows are numbered from 1 on the x axis; blows without a preferred solution are left out.
class CapacityByBlowView : public PlotView {
  Q_OBJECT

 public:
  //! Curve ids.
  static const QString kCapacity;  //!< R_o = S_o + S_p
  static const QString kLow;       //!< lower end of the capacity range
  static const QString kHigh;      //!< upper end of the capacity range
  //! Marker id of the shown blow.
  static const QString kCurrent;

  //! An empty chart.
  explicit CapacityByBlowView(QWidget* parent = nullptr);

  //! Shows \p blows.
  void setBlows(std::vector<BlowSummary> blows);
  //! Marks blow \p index (0-based; -1: none).
  void setCurrent(int index);
  //! Unit system of the capacity axis.
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }

 private:
  void redraw();

  std::vector<BlowSummary> m_blows;
  int m_current = -1;
  units::System m_system = units::System::SI;
};

}  // namespace dm
