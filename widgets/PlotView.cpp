#include "widgets/PlotView.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <qwt_interval.h>
#include <qwt_legend.h>
#include <qwt_legend_data.h>
#include <qwt_legend_label.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_renderer.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>
#include <QBrush>
#include <QFont>
#include <QPaintDevice>

#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"

namespace dm {

namespace {

//! Label text that stays readable on top of curves and grid.
QwtText markerText(const QString& label, const QColor& color) {
  QwtText text(label);
  text.setColor(color);
  text.setBackgroundBrush(QBrush(palette::kLabelUnderlay));
  QFont font = text.font();
  font.setPointSizeF(font.pointSizeF() > 0 ? font.pointSizeF() * 0.9 : 8.0);
  text.setFont(font);
  return text;
}

//! Gives the bottom and the top time scale the same end margins (each would keep room for its own end labels),
//! so that both backbones span the same pixels and a time on one stands over the same time on the other.
void alignTimeScales(QwtPlot& plot, bool on) {
  QwtScaleWidget* bottom = plot.axisWidget(QwtPlot::xBottom);
  QwtScaleWidget* top = plot.axisWidget(QwtPlot::xTop);
  int oldStart = 0, oldEnd = 0;
  bottom->getMinBorderDist(oldStart, oldEnd);
  bottom->setMinBorderDist(0, 0);
  top->setMinBorderDist(0, 0);
  if (on) {
    int bottomStart = 0, bottomEnd = 0, topStart = 0, topEnd = 0;
    bottom->getBorderDistHint(bottomStart, bottomEnd);
    top->getBorderDistHint(topStart, topEnd);
    const int start = std::max(bottomStart, topStart);
    const int end = std::max(bottomEnd, topEnd);
    bottom->setMinBorderDist(start, end);
    top->setMinBorderDist(start, end);
    if (start == oldStart && end == oldEnd) return;
  } else if (oldStart == 0 && oldEnd == 0) {
    return;
  }
  plot.updateLayout();
}

//! Tracker picker whose text is PlotView::readoutText (Qwt gives no other hook for the text).
class ReadoutPicker final : public QwtPlotPicker {
 public:
  ReadoutPicker(const PlotView* view, QWidget* canvas)
      : QwtPlotPicker(QwtPlot::xBottom, QwtPlot::yLeft, QwtPicker::NoRubberBand, QwtPicker::AlwaysOn, canvas),
        m_view(view) {}

 protected:
  QwtText trackerTextF(const QPointF& pos) const override {
    QwtText text(m_view->readoutText(pos));
    text.setBackgroundBrush(QBrush(palette::kReadoutBackground));
    return text;
  }

 private:
  const PlotView* m_view;
};

}  // namespace

PlotView::PlotView(QWidget* parent) : QwtPlot(parent) {
  setCanvasBackground(QBrush(palette::kCanvas));
  setAutoReplot(false);

  auto* grid = new QwtPlotGrid;  // owned by the plot once attached
  grid->setMajorPen(palette::kGrid, 0.0, Qt::DotLine);
  grid->attach(this);

  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  // Time axes end where the record ends instead of at the next round number.
  axisScaleEngine(QwtPlot::xBottom)->setAttribute(QwtScaleEngine::Floating, true);
  setAxisMaxMajor(QwtPlot::xBottom, 12);
  // Two stacked plots must fit a 1600 x 1000 window; QwtPlot's own minimum hint is much taller.
  setMinimumSize(320, 200);

  m_zoomer = new QwtPlotZoomer(canvas());
  m_zoomer->setTrackerMode(QwtPicker::AlwaysOff);
  m_zoomer->setRubberBandPen(QPen(palette::kRubberBand, 1.0, Qt::DashLine));
  // Middle button belongs to the panner; Ctrl + right click steps back one zoom level,
  // Ctrl + Shift + right click forward again.
  m_zoomer->setMousePattern(QwtEventPattern::MouseSelect3, Qt::RightButton, Qt::ControlModifier);
  m_zoomer->setMousePattern(QwtEventPattern::MouseSelect6, Qt::RightButton, Qt::ControlModifier | Qt::ShiftModifier);

  m_panner = new QwtPlotPanner(canvas());
  m_panner->setMouseButton(Qt::MiddleButton);

  m_picker = new ReadoutPicker(this, canvas());
  m_picker->setStateMachine(new QwtPickerTrackerMachine);
  connect(m_picker, qOverload<const QPointF&>(&QwtPlotPicker::moved), this,
          [this](const QPointF& p) { Q_EMIT cursorMoved(p.x(), p.y()); });

  // Created after the pickers, so that it sees the canvas events first (a press on a marker is no zoom).
  m_dragger = new MarkerDragger(this);
  m_dragger->setHandleSource([this] { return dragHandles(); });
  connect(m_dragger, &MarkerDragger::dragged, this, [this](const QString& id, double value) {
    const auto it = m_markers.constFind(id);
    if (it == m_markers.constEnd()) return;
    const bool vertical = it->vertical;
    setMarkerValue(id, value);
    replot();
    if (vertical) Q_EMIT markerMoved(id, value);
  });
  connect(m_dragger, &MarkerDragger::dragFinished, this, [this](const QString& id, double, double) {
    const auto it = m_markers.constFind(id);
    if (it != m_markers.constEnd() && it->vertical) Q_EMIT markerReleased(id, it->item->xValue());
  });
  canvas()->setCursor(Qt::CrossCursor);
  // The L/c axis follows zoom, pan and autoscale of the bottom one: updateAxes() lays out xBottom before xTop,
  // so the top axis takes the new interval in the same replot.
  connect(axisWidget(QwtPlot::xBottom), &QwtScaleWidget::scaleDivChanged, this, &PlotView::syncTravelTimeAxis);
  // Either scale's labels can change the margins both need (the top one need not change when the bottom does).
  for (const int axis : {QwtPlot::xBottom, QwtPlot::xTop})
    connect(axisWidget(axis), &QwtScaleWidget::scaleDivChanged, this,
            [this] { alignTimeScales(*this, m_travelTimeX > 0.0); });
  enableAxis(QwtPlot::xTop, false);
}

PlotView::~PlotView() = default;

void PlotView::setAxisQuantities(const QString& xName, const QString& xUnit, const QString& yName,
                                 const QString& yUnit) {
  m_xName = xName;
  m_xUnit = xUnit;
  m_yName = yName;
  m_yUnit = yUnit;
  setAxisTitle(QwtPlot::xBottom, xUnit.isEmpty() ? xName : QStringLiteral("%1 (%2)").arg(xName, xUnit));
  setAxisTitle(QwtPlot::yLeft, yUnit.isEmpty() ? yName : QStringLiteral("%1 (%2)").arg(yName, yUnit));
}

QwtPlotCurve* PlotView::setCurve(const QString& id, const QString& title, EigenSeriesData* series, const QPen& pen) {
  if (series == nullptr) throw std::invalid_argument("PlotView::setCurve: null data");
  QwtPlotCurve* c = m_curves.value(id, nullptr);
  if (c == nullptr) {
    c = new QwtPlotCurve(title);
    c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    c->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
    c->attach(this);
    m_curves.insert(id, c);
  }
  c->setTitle(title);
  c->setPen(pen);
  c->setData(series);  // the curve owns the series and deletes the previous one
  syncLegendEntry(c);
  return c;
}

QwtPlotCurve* PlotView::curve(const QString& id) const { return m_curves.value(id, nullptr); }

QStringList PlotView::curveIds() const { return m_curves.keys(); }

void PlotView::removeCurve(const QString& id) {
  QwtPlotCurve* c = m_curves.take(id);
  if (c == nullptr) return;
  c->detach();
  delete c;
}

void PlotView::setLegendToggles(bool on) {
  auto* lg = qobject_cast<QwtLegend*>(legend());
  if (!lg) return;
  lg->setDefaultItemMode(on ? QwtLegendData::Checkable : QwtLegendData::ReadOnly);
  disconnect(lg, &QwtLegend::checked, this, nullptr);
  m_legendToggles = on;
  if (!on) return;
  connect(lg, &QwtLegend::checked, this, [this](const QVariant& info, bool checked, int) {
    if (m_syncingLegend) return;  // an entry ticked to match its curve, not a click
    const QwtPlotItem* item = infoToItem(info);
    for (auto it = m_curves.constBegin(); it != m_curves.constEnd(); ++it)
      if (it.value() == item) {
        it.value()->setVisible(checked);
        replot();
        Q_EMIT curveToggled(it.key(), checked);
      }
  });
  updateLegend();
  for (QwtPlotCurve* c : m_curves) syncLegendEntry(c);
}

bool PlotView::setCurveVisible(const QString& id, bool visible) {
  QwtPlotCurve* c = m_curves.value(id, nullptr);
  if (c == nullptr) return false;
  c->setVisible(visible);
  syncLegendEntry(c);
  return true;
}

void PlotView::syncLegendEntry(QwtPlotCurve* c) {
  // Views with a legend logic of their own (TraceView's channels) are left alone.
  auto* lg = m_legendToggles ? qobject_cast<QwtLegend*>(legend()) : nullptr;
  if (!lg) return;
  // Qwt 6.1's QwtLegendLabel::setChecked() blocks its signals; the guard keeps a version that does not from
  // reporting this as a click.
  m_syncingLegend = true;
  if (auto* label = qobject_cast<QwtLegendLabel*>(lg->legendWidget(itemToInfo(c)))) label->setChecked(c->isVisible());
  m_syncingLegend = false;
}

QwtPlotMarker* PlotView::ensureMarker(const QString& id, bool vertical) {
  auto it = m_markers.find(id);
  if (it != m_markers.end() && it->vertical != vertical) {
    removeMarker(id);
    it = m_markers.end();
  }
  if (it == m_markers.end()) {
    Marker m;
    m.item = new QwtPlotMarker(id);
    m.item->setLineStyle(vertical ? QwtPlotMarker::VLine : QwtPlotMarker::HLine);
    m.item->setSpacing(3);
    m.item->setZ(30.0);  // above curves (20) and grid (10)
    m.item->attach(this);
    m.vertical = vertical;
    it = m_markers.insert(id, m);
  }
  return it->item;
}

void PlotView::setVerticalMarker(const QString& id, double x, const QString& label, const QColor& color, bool draggable,
                                 Qt::Alignment labelAlignment) {
  QwtPlotMarker* m = ensureMarker(id, true);
  m->setXValue(x);
  m->setLinePen(color, 1.5, draggable ? Qt::SolidLine : Qt::DashLine);
  m->setLabel(markerText(label, color));
  m->setLabelAlignment(labelAlignment);
  m_markers[id].draggable = draggable;
}

void PlotView::setHorizontalMarker(const QString& id, double y, const QString& label, const QColor& color,
                                   Qt::Alignment labelAlignment) {
  QwtPlotMarker* m = ensureMarker(id, false);
  m->setYValue(y);
  m->setLinePen(color, 1.0, Qt::DashDotLine);
  m->setLabel(markerText(label, color));
  m->setLabelAlignment(labelAlignment);
}

bool PlotView::hasMarker(const QString& id) const { return m_markers.contains(id); }

std::optional<double> PlotView::markerValue(const QString& id) const {
  const auto it = m_markers.constFind(id);
  if (it == m_markers.constEnd()) return std::nullopt;
  return it->vertical ? it->item->xValue() : it->item->yValue();
}

bool PlotView::setMarkerValue(const QString& id, double value) {
  const auto it = m_markers.find(id);
  if (it == m_markers.end()) return false;
  if (it->vertical)
    it->item->setXValue(value);
  else
    it->item->setYValue(value);
  return true;
}

bool PlotView::setMarkerDraggable(const QString& id, bool draggable) {
  const auto it = m_markers.find(id);
  if (it == m_markers.end()) return false;
  it->draggable = draggable;
  return true;
}

bool PlotView::setMarkerLabelOrientation(const QString& id, Qt::Orientation orientation) {
  const auto it = m_markers.find(id);
  if (it == m_markers.end()) return false;
  it->item->setLabelOrientation(orientation);
  return true;
}

QStringList PlotView::markerIds() const { return m_markers.keys(); }

void PlotView::removeMarker(const QString& id) {
  const auto it = m_markers.find(id);
  if (it == m_markers.end()) return;
  m_dragger->cancel(id);
  it->item->detach();
  delete it->item;
  m_markers.erase(it);
}

void PlotView::clearMarkers() {
  for (const QString& id : m_markers.keys()) removeMarker(id);
}

void PlotView::rescale() {
  setAxisAutoScale(QwtPlot::xBottom, true);
  setAxisAutoScale(QwtPlot::yLeft, true);
  updateAxes();
  replot();
  m_zoomer->setZoomBase(false);
}

void PlotView::setTravelTimeAxis(double travelTime_x) {
  m_travelTimeX = std::isfinite(travelTime_x) && travelTime_x > 0.0 ? travelTime_x : 0.0;
  const bool on = m_travelTimeX > 0.0;
  enableAxis(QwtPlot::xTop, on);
  if (!on) {
    alignTimeScales(*this, false);
    return;
  }
  setAxisTitle(QwtPlot::xTop, QStringLiteral("t/(L/c)"));
  setAxisMaxMajor(QwtPlot::xTop, 12);
  syncTravelTimeAxis();
  alignTimeScales(*this, true);  // for when neither scale changes at the next replot
}

void PlotView::syncTravelTimeAxis() {
  if (!(m_travelTimeX > 0.0)) return;
  const QwtInterval x = axisInterval(QwtPlot::xBottom);
  setAxisScale(QwtPlot::xTop, x.minValue() / m_travelTimeX, x.maxValue() / m_travelTimeX);
}

QString PlotView::readoutText(const QPointF& point) const {
  auto part = [](const QString& name, const QString& unit, double v) {
    const QString value = QString::number(v, 'g', 5);
    const QString withUnit = unit.isEmpty() ? value : value + QLatin1Char(' ') + unit;
    return name.isEmpty() ? withUnit : name + QStringLiteral(" = ") + withUnit;
  };
  // An axis shared by several quantities ("F, Z\u00B7v") names none of them: the cursor's height is a level in
  // the axis unit, not a value of F or of Z\u00B7v (issue #20).
  const bool shared = m_yName.contains(QLatin1Char(','));
  return part(m_xName, m_xUnit, point.x()) + QStringLiteral(", ") +
         part(shared ? QString() : m_yName, m_yUnit, point.y());
}

void PlotView::renderTo(QPaintDevice& device) {
  QwtPlotRenderer renderer;
  renderer.renderTo(this, device);
}

std::vector<MarkerDragger::Handle> PlotView::dragHandles() const {
  std::vector<MarkerDragger::Handle> handles;
  for (auto it = m_markers.constBegin(); it != m_markers.constEnd(); ++it) {
    if (!it->draggable) continue;
    MarkerDragger::Handle h;
    h.id = it.key();
    h.along = it->vertical ? Qt::Horizontal : Qt::Vertical;
    h.value = it->vertical ? it->item->xValue() : it->item->yValue();
    handles.push_back(h);
  }
  return handles;
}

}  // namespace dm
