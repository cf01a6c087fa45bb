#pragma once
//! \file PlotTitle.h
//! Bold plot titles that the plot layout measures in the font they are drawn with.

#include <QString>

class QwtPlot;

namespace dm {

//! How large setBoldTitle() draws a title.
enum class TitleSize {
  Label,   //!< the font of QwtPlot's title label (figures, match, doctor and run monitor views)
  Compact  //!< 1.1 x the application font, for the main window's stacked trace and Delta views
};

//! Sets a bold title on \p plot. TitleSize::Label takes the font of QwtPlot's title label (its family and
//! size), so the layout reserves the height the title is drawn with: a QwtText in its default font was
//! measured in the application font but drawn in the label's larger one, and was cut on Qt 6.
//! TitleSize::Compact sets the size explicitly (1.1 x the application font), so it is measured as drawn too.
//! \p wordWrap breaks the title into lines as wide as the plot (a chart in a narrow dock); the plot layout
//! gives it the height of those lines.
void setBoldTitle(QwtPlot& plot, const QString& title, TitleSize size = TitleSize::Label, bool wordWrap = false);

}  // namespace dm
