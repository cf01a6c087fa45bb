#include "widgets/SiteDepthView.h"

#include <algorithm>
#include <utility>

#include <qwt_plot_curve.h>
#include <qwt_symbol.h>
#include <QBrush>

#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"
#include "widgets/PlotTitle.h"

namespace dm {

const QString SiteDepthView::kCapacity = QStringLiteral("R_o");
const QString SiteDepthView::kShaft = QStringLiteral("shaft");
const QString SiteDepthView::kToe = QStringLiteral("toe");
const QString SiteDepthView::kRequired = QStringLiteral("required");

SiteDepthView::SiteDepthView(QWidget* parent) : PlotView(parent) {
  setMinimumHeight(240);
  setToolTip(
      QStringLiteral("R_o, shaft and toe of each matched end-of-drive blow at the depth the driving log gives it"));
  setUnitSystem(units::System::SI);
}

void SiteDepthView::setProfile(SiteCapacityProfile profile) {
  m_profile = std::move(profile);
  redraw();
}

void SiteDepthView::setUnitSystem(units::System system) {
  m_system = system;
  const bool us = system == units::System::US;
  setAxisQuantities(QStringLiteral("resistance"), us ? QStringLiteral("kip") : QStringLiteral("kN"),
                    QStringLiteral("depth"), us ? QStringLiteral("ft") : QStringLiteral("m"));
  redraw();
}

void SiteDepthView::setCompact(bool compact) {
  m_compact = compact;
  setAxisMaxMajor(QwtPlot::xBottom, compact ? 5 : 8);  // "1,400" labels touched in a 400 px dock
  redraw();
}

void SiteDepthView::redraw() {
  for (const QString& id : {kCapacity, kShaft, kToe}) removeCurve(id);
  removeMarker(kRequired);
  const bool us = m_system == units::System::US;
  const SeriesMap force{1.0 / (us ? units::kip : units::kN), 0.0};
  const SeriesMap length{1.0 / (us ? units::ft : 1.0), 0.0};
  const auto n = static_cast<Eigen::Index>(m_profile.blows.size());
  double right = 0.0, bottom = 0.0;
  if (n > 0) {
    Eigen::VectorXd depth(n), ro(n), shaft(n), toe(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const SiteBlowResult& b = m_profile.blows[static_cast<std::size_t>(k)];
      depth(k) = *b.depth_m;
      ro(k) = b.result.capacity_N;
      shaft(k) = b.result.shaft_N;
      toe(k) = b.result.toe_N;
    }
    // x is the resistance, y the depth: the chart reads down the pile like the driving log.
    const auto add = [&](const QString& id, const QString& title, const Eigen::VectorXd& x, const QColor& colour,
                         QwtSymbol::Style style) {
      QwtPlotCurve* c = setCurve(id, title, new EigenSeriesData(x, depth, force, length), QPen(colour, 1.6));
      c->setSymbol(new QwtSymbol(style, QBrush(colour), QPen(colour), QSize(8, 8)));
    };
    add(kCapacity, QStringLiteral("R_o"), ro, palette::kBlue, QwtSymbol::Ellipse);
    add(kShaft, QStringLiteral("shaft"), shaft, palette::kGreen, QwtSymbol::Rect);
    add(kToe, QStringLiteral("toe"), toe, palette::kOrange, QwtSymbol::Triangle);
    right = force.apply(ro.maxCoeff());
    bottom = length.apply(depth.maxCoeff());
  }
  if (m_profile.requiredCapacity_N) {
    // In a dock the label goes left of the line: on its right it ran off the narrow canvas.
    setVerticalMarker(kRequired, force.apply(*m_profile.requiredCapacity_N), QStringLiteral("required"), palette::kRed,
                      false, Qt::AlignTop | (m_compact ? Qt::AlignLeft : Qt::AlignRight));
    right = std::max(right, force.apply(*m_profile.requiredCapacity_N));
  }
  rescale();
  // From zero on both axes: resistance in proportion, depth from grade; depth grows downward.
  setAxisScale(QwtPlot::xBottom, 0.0, right > 0.0 ? 1.15 * right : 1.0);
  setAxisScale(QwtPlot::yLeft, bottom > 0.0 ? 1.08 * bottom : 1.0, 0.0);
  const QString date =
      m_profile.eventDate.empty()
          ? QStringLiteral("no end-of-drive event")
          : (m_compact ? QStringLiteral("EOD %1") : QStringLiteral("end of drive %1"))  // EOD as in the site tree
                .arg(QString::fromStdString(m_profile.eventDate));
  const QString pile = QString::fromStdString(m_profile.pileName);
  if (m_compact)  // broken into lines as wide as the dock
    setBoldTitle(*this, QStringLiteral("Pile %1: %2\n%3 matched blows").arg(pile, date).arg(n), TitleSize::Compact,
                 true);
  else
    setBoldTitle(*this,
                 QStringLiteral("Pile %1: capacity against depth, %2 (%3 matched blows)").arg(pile, date).arg(n));
  updateLegend();
  replot();
}

}  // namespace dm
