#include "widgets/ExtremaView.h"

#include <qwt_scale_engine.h>

#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"

namespace dm {

const QString ExtremaView::kCompression = QStringLiteral("max compression stress");
const QString ExtremaView::kTension = QStringLiteral("max tension stress");
const QString ExtremaView::kPeakTension = QStringLiteral("peak tension");

ExtremaView::ExtremaView(QWidget* parent) : PlotView(parent) {
  setTitle(QStringLiteral("Extrema along the pile"));
  axisScaleEngine(QwtPlot::yLeft)->setAttribute(QwtScaleEngine::Inverted, true);  // depth downwards
  redraw();
}

void ExtremaView::setUnitSystem(units::System system) {
  m_system = system;
  redraw();
}

void ExtremaView::setExtrema(const PileExtrema& extrema) {
  m_extrema = extrema;
  redraw();
}

void ExtremaView::clear() { setExtrema(PileExtrema{}); }

void ExtremaView::redraw() {
  const bool us = m_system == units::System::US;
  const double stress = us ? units::ksi : 1e6;
  const double depthUnit = us ? units::ft : 1.0;
  const QString stressName = us ? QStringLiteral("ksi") : QStringLiteral("MPa");
  const QString depthName = us ? QStringLiteral("ft") : QStringLiteral("m");
  setAxisQuantities(QStringLiteral("max stress over the blow"), stressName, QStringLiteral("depth below gauges"),
                    depthName);
  removeCurve(kCompression);
  removeCurve(kTension);
  clearMarkers();
  if (!m_extrema.empty()) {
    const SeriesMap s{1.0 / stress, 0.0};
    const SeriesMap z{1.0 / depthUnit, 0.0};
    setCurve(kCompression, QStringLiteral("max compression stress"),
             new EigenSeriesData(m_extrema.maxCompressionStress(), m_extrema.depth(), s, z),
             QPen(palette::kGreen, 1.8));
    setCurve(kTension, QStringLiteral("max tension stress"),
             new EigenSeriesData(m_extrema.maxTensionStress(), m_extrema.depth(), s, z), QPen(palette::kPurple, 1.8));
    const PileExtrema::Peak t = m_extrema.peakTensionStress();
    setHorizontalMarker(kPeakTension, t.depth_m / depthUnit,
                        QStringLiteral("max tension %1 %2 at %3 %4, t = %5 ms")
                            .arg(t.value / stress, 0, 'f', us ? 2 : 1)
                            .arg(stressName)
                            .arg(t.depth_m / depthUnit, 0, 'f', 2)
                            .arg(depthName)
                            .arg(t.time_s / units::ms, 0, 'f', 2),
                        palette::kPurple, Qt::AlignTop | Qt::AlignRight);
  }
  rescale();
}

}  // namespace dm
