#pragma once
//! \file StatusLight.h
//! The data-quality traffic light, one look for the Data quality dock, the blow navigator and the status bar:
//! the colour of a status and the round icon drawn in it.

#include <QColor>
#include <QIcon>
#include <QPainter>
#include <QPixmap>

#include "quality/QualityStatus.h"
#include "widgets/Palette.h"

namespace dm {

//! Green, orange or red.
inline QColor statusColor(QualityStatus s) {
  switch (s) {
    case QualityStatus::Pass:
      return palette::kGreen;
    case QualityStatus::Warn:
      return palette::kOrange;
    case QualityStatus::Fail:
      return palette::kRed;
  }
  return palette::kGrey;
}

//! A round light of \p fill, \p size pixels square, with a thin dark rim.
inline QIcon statusLight(const QColor& fill, int size) {
  QPixmap pm(size, size);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(palette::kBlack, 0.8));
  p.setBrush(fill);
  p.drawEllipse(QRectF(1.5, 1.5, size - 3.0, size - 3.0));
  return QIcon(pm);
}

}  // namespace dm
