#pragma once
//! \file ErrorText.h
//! How the workstation words a file that cannot be read: one rule for the document and its controllers.

#include <exception>

#include <QString>

#include "record/RecordError.h"

namespace dm {

//! "File: …\nLine: …\nReason: …" for the open dialogs (a RecordError names file and line; another
//! exception is put under \p path).
inline QString recordErrorText(const std::exception& e, const QString& path) {
  if (const auto* r = dynamic_cast<const RecordError*>(&e)) {
    QString text = QStringLiteral("File: %1\n").arg(QString::fromStdString(r->file()));
    if (r->line() > 0) text += QStringLiteral("Line: %1\n").arg(r->line());
    return text + QStringLiteral("Reason: %1").arg(QString::fromStdString(r->reason()));
  }
  return QStringLiteral("File: %1\nReason: %2").arg(path, QString::fromStdString(e.what()));
}

//! One line: a RecordError's own message (it names file and line), else "path: reason".
inline QString fileErrorText(const std::exception& e, const QString& path) {
  if (dynamic_cast<const RecordError*>(&e)) return QString::fromStdString(e.what());
  return path + QStringLiteral(": ") + QString::fromStdString(e.what());
}

}  // namespace dm
