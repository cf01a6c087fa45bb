#include "widgets/MarkerDragger.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <qwt_scale_map.h>
#include <QEvent>
#include <QMouseEvent>
#include <QWidget>

#include "widgets/EventPosition.h"

namespace dm {

MarkerDragger::MarkerDragger(QwtPlot* plot, int xAxis, int yAxis)
    : QObject(plot), m_plot(plot), m_xAxis(xAxis), m_yAxis(yAxis) {
  if (plot == nullptr) throw std::invalid_argument("MarkerDragger: null plot");
  // Event filters run last-installed first: ahead of the zoomer's rubber band and the panner.
  plot->canvas()->installEventFilter(this);
  plot->canvas()->setMouseTracking(true);  // the hover cursor needs moves without a button
}

void MarkerDragger::setHandleSource(HandleSource source) { m_source = std::move(source); }

void MarkerDragger::setTolerance(double tolerance_px) {
  if (!(tolerance_px >= 0.0) || !std::isfinite(tolerance_px))
    throw std::invalid_argument("MarkerDragger::setTolerance: the tolerance must be finite and >= 0 pixels");
  m_tolerancePx = tolerance_px;
}

void MarkerDragger::setIdleCursor(Qt::CursorShape shape) { m_idleCursor = shape; }

void MarkerDragger::cancel(const QString& id) {
  if (!id.isEmpty() && m_dragged == id) m_dragged.clear();
}

double MarkerDragger::distance(const Handle& handle, const QPointF& pos) const {
  if (!std::isfinite(handle.value)) return -1.0;
  const bool alongX = handle.along == Qt::Horizontal;
  const double p = alongX ? pos.x() : pos.y();
  const QwtScaleMap map = m_plot->canvasMap(axisOf(handle.along));
  const double end = map.transform(handle.value);
  if (!handle.across.isValid()) {
    const double d = std::fabs(end - p);
    return d <= m_tolerancePx ? d : -1.0;
  }
  // A bar: inside its band across, and on it or up to the tolerance past either end along.
  const QwtScaleMap acrossMap = m_plot->canvasMap(axisOf(alongX ? Qt::Vertical : Qt::Horizontal));
  const double c0 = acrossMap.transform(handle.across.minValue());
  const double c1 = acrossMap.transform(handle.across.maxValue());
  const double q = alongX ? pos.y() : pos.x();
  if (q < std::min(c0, c1) || q > std::max(c0, c1)) return -1.0;
  const double start = map.transform(handle.origin);
  const double lo = std::min(start, end);
  const double hi = std::max(start, end);
  const double d = p < lo ? lo - p : (p > hi ? p - hi : 0.0);
  return d <= m_tolerancePx ? d : -1.0;
}

const MarkerDragger::Handle* MarkerDragger::nearest(const std::vector<Handle>& handles, const QPointF& pos) const {
  const Handle* best = nullptr;
  double bestDistance = m_tolerancePx;
  for (const Handle& h : handles) {
    const double d = distance(h, pos);
    // On a tie the later handle wins (PlotView's markers come sorted by id, as they always did).
    if (d >= 0.0 && d <= bestDistance) {
      bestDistance = d;
      best = &h;
    }
  }
  return best;
}

QString MarkerDragger::handleAt(const QPointF& pos) const {
  if (!m_source) return {};
  const std::vector<Handle> handles = m_source();
  const Handle* h = nearest(handles, pos);
  return h ? h->id : QString();
}

bool MarkerDragger::eventFilter(QObject* object, QEvent* event) {
  if (object != m_plot->canvas()) return QObject::eventFilter(object, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      const auto* me = static_cast<QMouseEvent*>(event);
      if (me->button() != Qt::LeftButton || me->modifiers() != Qt::NoModifier || !m_source) return false;
      const std::vector<Handle> handles = m_source();
      const Handle* h = nearest(handles, eventPos(me));
      if (h == nullptr) return false;
      if (h->fixed) {
        Q_EMIT clicked(h->id);
        return true;
      }
      m_grabbed = *h;
      m_dragged = h->id;
      m_value = h->value;
      Q_EMIT dragStarted(m_grabbed.id, m_value);
      return true;  // not a zoom rectangle
    }
    case QEvent::MouseMove: {
      const auto* me = static_cast<QMouseEvent*>(event);
      if (!m_dragged.isEmpty()) {
        const bool alongX = m_grabbed.along == Qt::Horizontal;
        const QwtScaleMap map = m_plot->canvasMap(axisOf(m_grabbed.along));
        const QwtInterval limits = m_grabbed.limits.isValid()
                                       ? m_grabbed.limits
                                       : QwtInterval(std::min(map.s1(), map.s2()), std::max(map.s1(), map.s2()));
        const QPointF pos = eventPos(me);
        m_value = std::clamp(map.invTransform(alongX ? pos.x() : pos.y()), limits.minValue(), limits.maxValue());
        Q_EMIT dragged(m_grabbed.id, m_value);
        return true;
      }
      if (!m_source) return false;
      const std::vector<Handle> handles = m_source();
      const Handle* h = nearest(handles, eventPos(me));
      Qt::CursorShape shape = m_idleCursor;
      if (h != nullptr) {
        const bool alongX = h->along == Qt::Horizontal;
        if (h->across.isValid())
          shape = alongX ? Qt::SizeHorCursor : Qt::SizeVerCursor;
        else
          shape = alongX ? Qt::SplitHCursor : Qt::SplitVCursor;
      }
      m_plot->canvas()->setCursor(shape);
      return false;  // the readout picker tracks the cursor too
    }
    case QEvent::MouseButtonRelease: {
      const auto* me = static_cast<QMouseEvent*>(event);
      if (m_dragged.isEmpty() || me->button() != Qt::LeftButton) return false;
      m_dragged.clear();
      Q_EMIT dragFinished(m_grabbed.id, m_grabbed.value, m_value);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace dm
