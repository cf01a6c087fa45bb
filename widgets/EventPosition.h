#pragma once
//! \file EventPosition.h
//! The position of a mouse event in widget coordinates, on Qt 5 and Qt 6 (one definition for every view).

#include <QMouseEvent>
#include <QPointF>
#include <QtGlobal>

namespace dm {

//! Qt 6 has QMouseEvent::position(); Qt 5.15 localPos() (deprecated in Qt 6).
inline QPointF eventPos(const QMouseEvent* event) {
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
  return event->position();
#else
  return event->localPos();
#endif
}

}  // namespace dm
