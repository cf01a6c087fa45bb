#pragma once
//! \file Palette.h
//! The one colour palette of DeltaMatch plots and figures: distinct in print and for the common colour
//! deficiencies. Views and figures use these names so that a curve keeps its colour everywhere.

#include <QColor>

namespace dm::palette {

inline const QColor kBlue(0, 80, 190);
inline const QColor kRed(200, 30, 30);
inline const QColor kGreen(0, 140, 60);
inline const QColor kOrange(230, 120, 0);
inline const QColor kPurple(120, 50, 160);
inline const QColor kGrey(110, 110, 110);
inline const QColor kBlack(20, 20, 20);
inline const QColor kTeal(0, 150, 150);

}  // namespace dm::palette
