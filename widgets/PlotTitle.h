#pragma once
//! \file PlotTitle.h
//! Bold plot titles that the plot layout measures in the font they are drawn with.

#include <QString>

class QwtPlot;

namespace dm {

//! Sets a bold title on \p plot in the font of QwtPlot's title label (its family and size), so the layout
//! reserves the height the title is drawn with. A QwtText in its default font was measured in the
//! application font but drawn in the label's larger one, and was cut on Qt 6.
void setBoldTitle(QwtPlot& plot, const QString& title);

}  // namespace dm
