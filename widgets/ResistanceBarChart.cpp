#include "widgets/ResistanceBarChart.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <qwt_graphic.h>
#include <qwt_interval.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_item.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>
#include <QBrush>
#include <QFontMetricsF>
#include <QPainter>

#include "widgets/Palette.h"

namespace dm {

namespace {

constexpr double kGrab_px = 8.0;  //!< an S0 bar can be grabbed this far past its end

//! Fractions of an element's depth range taken by the S0 bar (upper) and the damping bar (lower).
constexpr double kUltimateBand[2] = {0.10, 0.55};
constexpr double kDampingBand[2] = {0.58, 0.90};

}  // namespace

//! Draws one kind of bar (S0 or damping) for all elements, with value labels.
class ResistanceBarChart::BarsItem final : public QwtPlotItem {
 public:
  BarsItem(const ResistanceBarChart* chart, bool ultimate, const QString& title)
      : QwtPlotItem(QwtText(title)), m_chart(chart), m_ultimate(ultimate) {
    setItemAttribute(QwtPlotItem::Legend, true);
    setItemAttribute(QwtPlotItem::AutoScale, false);  // the chart sets its scales
    setZ(20.0);
  }

  [[nodiscard]] int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 41; }

  //! Bar of element e in the painter coordinates of the maps.
  [[nodiscard]] QRectF rect(int e, const QwtScaleMap& xMap, const QwtScaleMap& yMap) const {
    const Bar& b = m_chart->m_bars[static_cast<std::size_t>(e)];
    const double* band = m_ultimate ? kUltimateBand : kDampingBand;
    const double value = m_ultimate ? m_chart->ultimateShown(e) : b.damping_N;
    const double ds = m_chart->depthScale();
    const double y0 = yMap.transform(ds * (b.top_m + band[0] * (b.bottom_m - b.top_m)));
    const double y1 = yMap.transform(ds * (b.top_m + band[1] * (b.bottom_m - b.top_m)));
    const double x0 = xMap.transform(0.0);
    const double x1 = xMap.transform(m_chart->forceScale() * value);
    return QRectF(QPointF(std::min(x0, x1), std::min(y0, y1)), QPointF(std::max(x0, x1), std::max(y0, y1)));
  }

  void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF&) const override {
    const QColor color = m_ultimate ? palette::kUltimate : palette::kDamping;
    QFont font = painter->font();
    font.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.85));
    painter->setFont(font);
    const QFontMetricsF fm(font);
    for (int e = 0; e < m_chart->elementCount(); ++e) {
      const Bar& b = m_chart->m_bars[static_cast<std::size_t>(e)];
      const QRectF r = rect(e, xMap, yMap);
      const bool dragged = m_ultimate && e == m_chart->m_dragging;
      painter->setPen(QPen(color.darker(140), e == m_chart->m_selected ? 2.5 : 1.0));
      painter->setBrush(dragged ? QBrush(color.lighter(150)) : QBrush(b.locked ? color.lighter(170) : color));
      painter->drawRect(r);
      if (b.locked) painter->fillRect(r, QBrush(color.darker(150), Qt::BDiagPattern));
      const double value = m_ultimate ? m_chart->ultimateShown(e) : b.damping_N;
      QString label =
          QString::number(m_chart->forceScale() * value, 'f', m_chart->unitSystem() == units::System::US ? 2 : 1);
      if (m_ultimate && b.locked) label += QStringLiteral(" (locked)");
      painter->setPen(QPen(palette::kInk));
      const QRectF textRect(r.right() + 4.0, r.center().y() - fm.height() / 2.0, fm.horizontalAdvance(label) + 2.0,
                            fm.height());
      painter->drawText(textRect, Qt::AlignLeft | Qt::AlignVCenter, label);
    }
  }

  [[nodiscard]] QwtGraphic legendIcon(int, const QSizeF& size) const override {
    return defaultIcon(QBrush(m_ultimate ? palette::kUltimate : palette::kDamping), size);
  }

 private:
  const ResistanceBarChart* m_chart;
  bool m_ultimate;
};

ResistanceBarChart::ResistanceBarChart(QWidget* parent) : PlotView(parent) {
  setTitle(tr("Resistance along the pile"));
  m_ultimateItem = new BarsItem(this, true, tr("S\u2080 (static, drag to edit)"));
  m_dampingItem = new BarsItem(this, false, tr("max damping force"));
  m_ultimateItem->attach(this);  // owned by the plot
  m_dampingItem->attach(this);
  setUnitSystem(units::System::SI);

  MarkerDragger* dragger = markerDragger();
  dragger->setTolerance(kGrab_px);
  connect(dragger, &MarkerDragger::clicked, this, [this](const QString& id) {
    const int e = barOf(id);
    if (e < 0) return;
    m_dragMoved = false;
    Q_EMIT elementClicked(e);  // a locked bar selects its element but does not move
  });
  connect(dragger, &MarkerDragger::dragStarted, this, [this](const QString& id, double) {
    const int e = barOf(id);
    if (e < 0) return;
    m_dragMoved = false;
    m_dragging = e;
    m_preview_N = m_bars[static_cast<std::size_t>(e)].ultimate_N;
  });
  connect(dragger, &MarkerDragger::dragged, this, [this](const QString& id, double force) {
    if (m_dragging < 0 || barOf(id) != m_dragging) return;
    m_preview_N = force / forceScale();
    m_dragMoved = true;
    replot();
  });
  connect(dragger, &MarkerDragger::dragFinished, this, [this](const QString& id, double, double) {
    const int e = barOf(id);
    if (e < 0 || e != m_dragging) return;
    const double value = m_preview_N;
    const bool moved = m_dragMoved;
    m_dragging = -1;
    replot();
    if (moved)
      Q_EMIT ultimateEditRequested(e, value);
    else
      Q_EMIT elementClicked(e);
  });
}

ResistanceBarChart::~ResistanceBarChart() = default;

double ResistanceBarChart::forceScale() const {
  return m_system == units::System::US ? 1.0 / units::kip : 1.0 / units::kN;
}

double ResistanceBarChart::depthScale() const { return m_system == units::System::US ? 1.0 / units::ft : 1.0; }

double ResistanceBarChart::ultimateShown(int e) const {
  return e == m_dragging ? m_preview_N : m_bars[static_cast<std::size_t>(e)].ultimate_N;
}

void ResistanceBarChart::setElements(const Eigen::Ref<const Eigen::VectorXd>& lowerDepth_m,
                                     const Eigen::Ref<const Eigen::VectorXd>& ultimate_N,
                                     const Eigen::Ref<const Eigen::VectorXd>& maxDamping_N,
                                     const QVector<bool>& locked) {
  const Eigen::Index n = lowerDepth_m.size();
  if (ultimate_N.size() != n || maxDamping_N.size() != n || locked.size() != n)
    throw std::invalid_argument("ResistanceBarChart::setElements: size mismatch");
  const bool sameElements = static_cast<Eigen::Index>(m_bars.size()) == n;
  m_bars.assign(static_cast<std::size_t>(n), Bar{});
  for (Eigen::Index e = 0; e < n; ++e) {
    Bar& b = m_bars[static_cast<std::size_t>(e)];
    b.top_m = e == 0 ? 0.0 : lowerDepth_m(e - 1);
    b.bottom_m = lowerDepth_m(e);
    b.ultimate_N = ultimate_N(e);
    b.damping_N = maxDamping_N(e);
    b.locked = locked[static_cast<int>(e)];
  }
  if (m_dragging >= n) {
    markerDragger()->cancel(barId(m_dragging));
    m_dragging = -1;
  }
  if (m_selected >= n) m_selected = -1;
  rescaleAxes(sameElements);
}

void ResistanceBarChart::setUnitSystem(units::System system) {
  m_system = system;
  const bool us = system == units::System::US;
  setAxisQuantities(tr("force"), us ? QStringLiteral("kip") : QStringLiteral("kN"), tr("depth"),
                    us ? QStringLiteral("ft") : QStringLiteral("m"));
  rescaleAxes(false);
}

void ResistanceBarChart::setSelectedElement(int e) {
  m_selected = (e >= 0 && e < elementCount()) ? e : -1;
  replot();
}

void ResistanceBarChart::rescaleAxes(bool keepForceScale) {
  double peak = 0.0;
  double length = 0.0;
  for (const Bar& b : m_bars) {
    peak = std::max({peak, b.ultimate_N, b.damping_N});
    length = std::max(length, b.bottom_m);
  }
  peak *= forceScale();
  // Keep the force axis while the bars fit comfortably, so that edits do not make every bar jump;
  // 30 % headroom leaves room to drag a bar longer (and for its value label).
  const bool fits = keepForceScale && m_forceMax > 0.0 && peak * 1.1 <= m_forceMax && peak * 3.0 >= m_forceMax;
  if (!fits) m_forceMax = peak > 0.0 ? 1.3 * peak : 1.0;
  setAxisScale(QwtPlot::xBottom, 0.0, m_forceMax);
  // Depth grows downwards, as along the pile: the scale runs from L at the bottom to 0 at the top.
  setAxisScale(QwtPlot::yLeft, length > 0.0 ? depthScale() * length : 1.0, 0.0);
  QwtPlot::updateAxes();
  replot();
  zoomer()->setZoomBase(false);
}

QRectF ResistanceBarChart::ultimateBarRect(int e) const {
  if (e < 0 || e >= elementCount()) return {};
  return m_ultimateItem->rect(e, canvasMap(QwtPlot::xBottom), canvasMap(QwtPlot::yLeft));
}

QRectF ResistanceBarChart::dampingBarRect(int e) const {
  if (e < 0 || e >= elementCount()) return {};
  return m_dampingItem->rect(e, canvasMap(QwtPlot::xBottom), canvasMap(QwtPlot::yLeft));
}

QString ResistanceBarChart::barId(int e) { return QStringLiteral("S0 bar %1").arg(e); }

int ResistanceBarChart::barOf(const QString& id) const {
  static const QString prefix = QStringLiteral("S0 bar ");
  if (!id.startsWith(prefix)) return -1;
  bool ok = false;
  const int e = id.mid(prefix.size()).toInt(&ok);
  return ok && e >= 0 && e < elementCount() ? e : -1;
}

std::vector<MarkerDragger::Handle> ResistanceBarChart::dragHandles() const {
  std::vector<MarkerDragger::Handle> handles = PlotView::dragHandles();
  const double ds = depthScale();
  for (int e = 0; e < elementCount(); ++e) {
    const Bar& b = m_bars[static_cast<std::size_t>(e)];
    MarkerDragger::Handle h;
    h.id = barId(e);
    h.along = Qt::Horizontal;
    h.value = forceScale() * ultimateShown(e);
    // The band BarsItem::rect draws the bar in, in depth display units.
    const double d0 = ds * (b.top_m + kUltimateBand[0] * (b.bottom_m - b.top_m));
    const double d1 = ds * (b.top_m + kUltimateBand[1] * (b.bottom_m - b.top_m));
    h.across = QwtInterval(std::min(d0, d1), std::max(d0, d1));
    h.origin = 0.0;
    h.fixed = b.locked;
    h.limits = QwtInterval(0.0, m_forceMax);
    handles.push_back(h);
  }
  return handles;
}

int ResistanceBarChart::ultimateBarAt(const QPointF& pos) const { return barOf(markerDragger()->handleAt(pos)); }

}  // namespace dm
