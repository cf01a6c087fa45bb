#include "widgets/PlotTitle.h"

#include <qwt_plot.h>
#include <qwt_text.h>
#include <qwt_text_label.h>
#include <QFont>

namespace dm {

void setBoldTitle(QwtPlot& plot, const QString& title, TitleSize size, bool wordWrap) {
  QwtText text(title);
  if (wordWrap) text.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
  QFont font;
  if (size == TitleSize::Compact) {
    font = text.font();
    font.setPointSizeF(font.pointSizeF() > 0 ? font.pointSizeF() * 1.1 : 10.0);
  } else {
    // Not QwtText's default font (the application font: 12 pt offscreen on Qt 5, 9 pt on Qt 6). QwtPlotLayout
    // measures a title in its own font, but QPainter takes the attributes that font leaves unset (the size)
    // from the title label's font (QwtPlot: 14 pt bold), so the text came out taller than its row.
    font = plot.titleLabel()->font();
  }
  font.setBold(true);
  text.setFont(font);
  plot.setTitle(text);
}

}  // namespace dm
