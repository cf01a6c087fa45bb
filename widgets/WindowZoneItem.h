#pragma once
//! \file WindowZoneItem.h
//! A shaded time window on a plot with a short tag and its meaning written inside it.

#include <qwt_plot_zoneitem.h>
#include <qwt_scale_map.h>
#include <QColor>
#include <QString>

namespace dm {

//! A vertical QwtPlotZoneItem (x interval, full height) that also draws, at the top of the canvas, a bold tag
//! ("W1") and below it a caption ("skin at 7.5 m"): across the window when it is wide enough on screen, else
//! along it (rotated). The caption stays readable on top of curves (white underlay). rtti() stays
//! Rtti_PlotZone, so the item is listed with the plot's other zones.
class WindowZoneItem : public QwtPlotZoneItem {
 public:
  //! A zone tinted with \p color (drawn translucent) labelled \p tag and \p caption.
  WindowZoneItem(const QString& tag, const QString& caption, const QColor& color);

  //! The bold tag, e.g. "W1".
  [[nodiscard]] const QString& tag() const { return m_tag; }
  //! The caption, e.g. the window's meaning.
  [[nodiscard]] const QString& caption() const { return m_caption; }

  //! The zone, then the tag and caption.
  void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
            const QRectF& canvasRect) const override;

 private:
  QString m_tag;
  QString m_caption;
  QColor m_color;
};

}  // namespace dm
