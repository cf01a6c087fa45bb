#pragma once
// Pixel counts for the widget tests that check what an off-screen render drew.

#include <cstdlib>

#include <QColor>
#include <QImage>

namespace dm::test {

//! Pixels of (about) colour \p c in \p image: each channel within 12 of it.
inline int countColour(const QImage& image, QColor c) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor p = image.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) < 12 && std::abs(p.green() - c.green()) < 12 &&
          std::abs(p.blue() - c.blue()) < 12)
        ++n;
    }
  return n;
}

}  // namespace dm::test
