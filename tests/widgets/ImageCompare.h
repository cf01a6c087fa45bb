#pragma once
// Golden-image comparison for figures: a pixel matches when every colour channel is within
// channelTolerance; the images match when at most maxMismatchFraction of the pixels do not. On a
// mismatch the helper prints the count and writes actual and diff images (mismatches red on a grey
// copy of the expected image) next to each other in the test's temporary folder.
// Set DM_UPDATE_GOLDEN=1 to (re)write the golden PNGs from the current rendering instead.

#include <cstdio>
#include <cstdlib>
#include <string>

#include <QColor>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QString>
#include <QtGlobal>

namespace dm::test {

//! The committed golden image \p name: tests/data/golden/NAME for Qt 5 (what CI builds), and
//! tests/data/golden/qt6/NAME for Qt 6, whose default offscreen font (9 pt against 12 pt) and Qwt 6.2 lay
//! the same figure out differently (README "Building against Qt 6"). Each set is held to the same tolerance.
inline QString goldenPath(const QString& name) {
  return QString::fromUtf8(DM_SOURCE_DIR) + QStringLiteral("/tests/data/golden/") +
         (QT_VERSION_MAJOR >= 6 ? QStringLiteral("qt6/") : QString()) + name;
}

struct ImageCompareResult {
  bool ok = false;
  long mismatches = 0;
  long pixels = 0;
  QString message;
};

inline ImageCompareResult compareToGolden(const QImage& actualIn, const QString& goldenPath, const QString& diffDir,
                                          int channelTolerance = 40, double maxMismatchFraction = 0.005) {
  ImageCompareResult r;
  const QImage actual = actualIn.convertToFormat(QImage::Format_ARGB32);
  if (qEnvironmentVariableIsSet("DM_UPDATE_GOLDEN")) {
    QDir().mkpath(QFileInfo(goldenPath).absolutePath());
    r.ok = actual.save(goldenPath, "PNG");
    r.message = QStringLiteral("updated %1").arg(goldenPath);
    return r;
  }
  const QImage golden = QImage(goldenPath).convertToFormat(QImage::Format_ARGB32);
  if (golden.isNull()) {
    r.message = QStringLiteral("cannot read golden image %1 (DM_UPDATE_GOLDEN=1 writes it)").arg(goldenPath);
    return r;
  }
  if (golden.size() != actual.size()) {
    r.message = QStringLiteral("size %1x%2, golden %3x%4")
                    .arg(actual.width())
                    .arg(actual.height())
                    .arg(golden.width())
                    .arg(golden.height());
    return r;
  }
  QImage diff = golden.convertToFormat(QImage::Format_Grayscale8).convertToFormat(QImage::Format_ARGB32);
  r.pixels = static_cast<long>(golden.width()) * golden.height();
  for (int y = 0; y < golden.height(); ++y)
    for (int x = 0; x < golden.width(); ++x) {
      const QRgb a = actual.pixel(x, y), g = golden.pixel(x, y);
      if (std::abs(qRed(a) - qRed(g)) > channelTolerance || std::abs(qGreen(a) - qGreen(g)) > channelTolerance ||
          std::abs(qBlue(a) - qBlue(g)) > channelTolerance) {
        ++r.mismatches;
        diff.setPixel(x, y, qRgb(255, 0, 0));
      }
    }
  r.ok = r.mismatches <= static_cast<long>(maxMismatchFraction * static_cast<double>(r.pixels));
  if (!r.ok) {
    const QString base = QFileInfo(goldenPath).completeBaseName();
    const QString actualPath = QDir(diffDir).filePath(base + QStringLiteral("-actual.png"));
    const QString diffPath = QDir(diffDir).filePath(base + QStringLiteral("-diff.png"));
    actual.save(actualPath, "PNG");
    diff.save(diffPath, "PNG");
    r.message = QStringLiteral("%1 of %2 pixels differ (allowed %3); wrote %4 and %5")
                    .arg(r.mismatches)
                    .arg(r.pixels)
                    .arg(static_cast<long>(maxMismatchFraction * static_cast<double>(r.pixels)))
                    .arg(actualPath, diffPath);
  } else {
    r.message = QStringLiteral("%1 of %2 pixels differ").arg(r.mismatches).arg(r.pixels);
  }
  return r;
}

}  // namespace dm::test
