#pragma once
//! \file Palette.h
//! The one colour palette of DeltaMatch plots and figures: distinct in print and for the common colour
//! deficiencies. Views and figures use these names so that a curve keeps its colour everywhere; no view
//! defines a colour of its own.

#include <QColor>

namespace dm::palette {

// Hues of the figures and status lights.
inline const QColor kBlue(0, 80, 190);
inline const QColor kRed(200, 30, 30);
inline const QColor kGreen(0, 140, 60);
inline const QColor kOrange(230, 120, 0);
inline const QColor kPurple(120, 50, 160);
inline const QColor kGrey(110, 110, 110);
inline const QColor kBlack(20, 20, 20);
inline const QColor kTeal(0, 150, 150);
inline const QColor kSkyBlue(70, 130, 220);
inline const QColor kPink(200, 60, 150);
inline const QColor kBrown(150, 100, 40);
inline const QColor kOlive(90, 90, 30);
inline const QColor kSilver(160, 160, 160);
inline const QColor kDarkGreen(0, 130, 60);

// Quantities of a blow, the same in the trace, Delta, doctor and static views.
inline const QColor kForce = kBlue;  //!< F, computed forces, load tests
inline const QColor kZv(200, 40, 40);
inline const QColor kRawForce(110, 150, 220);  //!< F + S_p and the S_p level
inline const QColor kFreeForce(0, 150, 140);   //!< F_free
inline const QColor kImpact(60, 60, 60);
inline const QColor kTMax = kDarkGreen;     //!< t_m
inline const QColor kTwoL(170, 90, 0);      //!< t_m + 2L/c
inline const QColor kFourL(120, 40, 150);   //!< t_m + 4L/c
inline const QColor kGuide(120, 120, 120);  //!< guides and thresholds
inline const QColor kBound(150, 150, 150);  //!< bounds and what is left out
//! The force channels F1..F4 and Z v1..Z v4: lighter than the averages, blues and greens for forces,
//! oranges and pinks for Z v.
inline const QColor kForceChannels[4] = {QColor(80, 160, 230), QColor(40, 170, 150), QColor(120, 120, 220),
                                         QColor(90, 190, 90)};
inline const QColor kZvChannels[4] = {QColor(240, 140, 60), QColor(220, 90, 170), QColor(190, 160, 40),
                                      QColor(160, 80, 60)};
//! The Delta windows E1, E2, E3 (tinted lightly where drawn, so curves stay readable on top).
inline const QColor kDeltaWindows[3] = {kSkyBlue, QColor(240, 150, 30), QColor(40, 170, 90)};
//! The criteria CR1, CR2, CR3 of the run monitor.
inline const QColor kCriteria[3] = {kSkyBlue, kOrange, kGreen};
//! Resistance Delta overlays, in turn: distinct from the F (blue), F_free (teal), Delta (black), Reduced
//! (purple) and Error (red) curves.
inline const QColor kOverlays[5] = {kOrange, kPink, kBrown, kOlive, kGreen};
//! Series of the standard figures, in turn.
inline const QColor kFigureCycle[9] = {kSilver, kOrange, kPurple, kTeal, kGreen, kBlue, kBrown, kPink, kOlive};

// The resistance bar chart.
inline const QColor kUltimate(52, 101, 164);  //!< S0 bars
inline const QColor kDamping(230, 140, 30);   //!< maximum damping force bars

// The doctor's windows by what they mean on the pile.
inline const QColor kRegionSignals(130, 60, 170);
inline const QColor kRegionSkin(40, 110, 220);
inline const QColor kRegionToe(235, 140, 20);
inline const QColor kRegionUnloading(30, 160, 90);

// Plot furniture.
inline const QColor kCanvas(255, 255, 255);  //!< canvas and exported image background
inline const QColor kGrid(200, 200, 200);
inline const QColor kRubberBand(30, 30, 160);
inline const QColor kInk(0, 0, 0);                       //!< value labels drawn on the canvas
inline const QColor kTagText(40, 40, 40);                //!< window tags and captions
inline const QColor kLabelUnderlay(255, 255, 255, 210);  //!< under marker labels and window tags
inline const QColor kBoxUnderlay(255, 255, 255, 220);    //!< under text boxes on the canvas
inline const QColor kReadoutBackground(255, 255, 224, 230);

// Tables, forms and rich text.
inline const QColor kLockedRow(232, 232, 232);
inline const QColor kChosenRow(210, 240, 210);
inline const QColor kFieldError(176, 0, 32);
inline const QColor kCriterionMet(0, 128, 0);  //!< ticks in the Delta view's window box
inline const QColor kCriterionNotMet(192, 0, 0);
inline const QColor kEditorMet(46, 125, 50);  //!< the resistance editor's criterion lines
inline const QColor kEditorNotMet(198, 40, 40);

}  // namespace dm::palette
