#pragma once
//! \file ExtremaView.h
//! Extrema along the pile over the blow (PileExtrema, issue #18): max compression and tension stress against
//! depth, with where and when the largest of each occurs (the driving-stress check, Ch. III.4).

#include "statics/PileExtrema.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

namespace dm {

//! Depth downwards on the vertical axis (m or ft), stress horizontally (MPa or ksi).
class ExtremaView : public PlotView {
  Q_OBJECT

 public:
  static const QString kCompression;  //!< curve: max compression stress per section
  static const QString kTension;      //!< curve: max tension stress per section
  static const QString kPeakTension;  //!< horizontal marker at the depth of the largest tension stress

  explicit ExtremaView(QWidget* parent = nullptr);
  void setUnitSystem(units::System system);     //!< redraws what is shown
  void setExtrema(const PileExtrema& extrema);  //!< an empty one clears the view
  void clear();

 private:
  void redraw();
  units::System m_system = units::System::SI;
  PileExtrema m_extrema;
};

}  // namespace dm
