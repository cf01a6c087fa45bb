#include "widgets/WindowZoneItem.h"

#include <algorithm>
#include <cmath>

#include <qwt_interval.h>
#include <qwt_scale_map.h>
#include <QBrush>
#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPen>

#include "widgets/Palette.h"

namespace dm {

namespace {
constexpr int kFillAlpha = 45;
constexpr double kPad = 3.0;
}  // namespace

WindowZoneItem::WindowZoneItem(const QString& tag, const QString& caption, const QColor& color)
    : m_tag(tag), m_caption(caption), m_color(color) {
  setOrientation(Qt::Vertical);
  QColor fill = color;
  fill.setAlpha(kFillAlpha);
  setBrush(QBrush(fill));
  setPen(QPen(color, 0.0, Qt::DotLine));
  setItemAttribute(QwtPlotItem::AutoScale, false);
  setZ(5.0);  // under the grid (z 10), the curves (z 20) and the markers
}

void WindowZoneItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                          const QRectF& canvasRect) const {
  QwtPlotZoneItem::draw(painter, xMap, yMap, canvasRect);
  const double x1 = xMap.transform(interval().minValue());
  const double x2 = xMap.transform(interval().maxValue());
  const double left = std::min(x1, x2);
  const double width = std::fabs(x2 - x1);
  if (left > canvasRect.right() || left + width < canvasRect.left()) return;

  painter->save();
  const QFont captionFont = painter->font();
  QFont tagFont = captionFont;
  tagFont.setBold(true);
  const QFontMetricsF tagMetrics(tagFont);
  const QFontMetricsF captionMetrics(captionFont);
  const double centre = left + 0.5 * width;
  double top = canvasRect.top() + kPad;

  // The tag, centred over the window.
  const QRectF tagRect(centre - 0.5 * tagMetrics.horizontalAdvance(m_tag) - kPad, top,
                       tagMetrics.horizontalAdvance(m_tag) + 2 * kPad, tagMetrics.height());
  painter->setPen(Qt::NoPen);
  painter->setBrush(palette::kLabelUnderlay);
  painter->drawRect(tagRect);
  painter->setFont(tagFont);
  painter->setPen(m_color.darker(150));
  painter->drawText(tagRect, Qt::AlignCenter, m_tag);
  top = tagRect.bottom() + kPad;

  if (!m_caption.isEmpty()) {
    painter->setFont(captionFont);
    const double textWidth = captionMetrics.horizontalAdvance(m_caption) + 2 * kPad;
    const double textHeight = captionMetrics.height();
    painter->setPen(Qt::NoPen);
    painter->setBrush(palette::kLabelUnderlay);
    if (textWidth <= width) {
      const QRectF r(centre - 0.5 * textWidth, top, textWidth, textHeight);
      painter->drawRect(r);
      painter->setPen(palette::kTagText);
      painter->drawText(r, Qt::AlignCenter, m_caption);
    } else {
      // Too narrow on screen: write along the window, reading downwards.
      painter->translate(centre + 0.5 * textHeight, top);
      painter->rotate(90.0);
      const QRectF r(0.0, 0.0, textWidth, textHeight);
      painter->drawRect(r);
      painter->setPen(palette::kTagText);
      painter->drawText(r, Qt::AlignCenter, m_caption);
    }
  }
  painter->restore();
}

}  // namespace dm
