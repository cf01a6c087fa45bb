#include "widgets/SiteSetupView.h"

#include <algorithm>
#include <utility>

#include <qwt_plot_curve.h>
#include <qwt_symbol.h>
#include <QBrush>

#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"
#include "widgets/PlotTitle.h"

namespace dm {

const QString SiteSetupView::kCapacity = QStringLiteral("R_o");
const QString SiteSetupView::kShaft = QStringLiteral("shaft");
const QString SiteSetupView::kToe = QStringLiteral("toe");
const QString SiteSetupView::kRequired = QStringLiteral("required");

SiteSetupView::SiteSetupView(QWidget* parent) : PlotView(parent) {
  setMinimumHeight(240);
  setToolTip(
      QStringLiteral("Each test event with its representative blow: the last matched blow of the end of "
                     "drive, the first of a restrike"));
  setUnitSystem(units::System::SI);
}

void SiteSetupView::setAnalysis(const std::string& pileName, SetupAnalysis analysis, std::optional<double> required_N) {
  m_pileName = pileName;
  m_analysis = std::move(analysis);
  m_requiredCapacity = required_N;
  redraw();
}

void SiteSetupView::setUnitSystem(units::System system) {
  m_system = system;
  setAxisQuantities(QStringLiteral("time since end of drive"), QStringLiteral("days"), QStringLiteral("resistance"),
                    system == units::System::US ? QStringLiteral("kip") : QStringLiteral("kN"));
  redraw();
}

void SiteSetupView::setCompact(bool compact) {
  m_compact = compact;
  setAxisMaxMajor(QwtPlot::xBottom, compact ? 5 : 8);  // half days crowded a 400 px dock
  redraw();
}

QString SiteSetupView::setupText() const {
  const std::optional<double> f = m_analysis.setupFactor();
  if (!f) {
    if (!m_analysis.reference()) return QStringLiteral("setup factor: no matched end-of-drive blow");
    return QStringLiteral("setup factor: no matched restrike blow");
  }
  QString text = QStringLiteral("setup factor R_restrike / R_EOD = %1").arg(*f, 0, 'f', 2);
  if (const std::optional<double> s = m_analysis.shaftSetupFactor())
    text += QStringLiteral(" (shaft %1)").arg(*s, 0, 'f', 2);
  return text;
}

QString SiteSetupView::compactSetupText() const {
  // The ratio is named in the tab's tooltip; the title of a chart in a dock has two lines at most.
  const std::optional<double> f = m_analysis.setupFactor();
  if (!f) return setupText();
  QString text = QStringLiteral("setup factor %1").arg(*f, 0, 'f', 2);
  if (const std::optional<double> s = m_analysis.shaftSetupFactor())
    text += QStringLiteral("\n(shaft %1)").arg(*s, 0, 'f', 2);
  return text;
}

void SiteSetupView::redraw() {
  for (const QString& id : {kCapacity, kShaft, kToe}) removeCurve(id);
  removeMarker(kRequired);
  const SeriesMap force{1.0 / (m_system == units::System::US ? units::kip : units::kN), 0.0};
  const std::vector<SetupPoint>& points = m_analysis.points();
  const auto n = static_cast<Eigen::Index>(points.size());
  double top = 0.0, last = 0.0;
  if (n > 0) {
    Eigen::VectorXd days(n), ro(n), shaft(n), toe(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const SetupPoint& p = points[static_cast<std::size_t>(k)];
      days(k) = p.days;
      ro(k) = p.result.capacity_N;
      shaft(k) = p.result.shaft_N;
      toe(k) = p.result.toe_N;
    }
    const auto add = [&](const QString& id, const QString& title, const Eigen::VectorXd& y, const QColor& colour,
                         QwtSymbol::Style style, Qt::PenStyle line) {
      QwtPlotCurve* c = setCurve(id, title, new EigenSeriesData(days, y, {}, force), QPen(colour, 1.6, line));
      c->setSymbol(new QwtSymbol(style, QBrush(colour), QPen(colour), QSize(9, 9)));
    };
    add(kCapacity, QStringLiteral("R_o"), ro, palette::kBlue, QwtSymbol::Ellipse, Qt::SolidLine);
    add(kShaft, QStringLiteral("shaft"), shaft, palette::kGreen, QwtSymbol::Rect, Qt::DashLine);
    add(kToe, QStringLiteral("toe"), toe, palette::kOrange, QwtSymbol::Triangle, Qt::DashLine);
    top = force.apply(ro.maxCoeff());
    last = days.maxCoeff();
  }
  if (m_requiredCapacity) {
    setHorizontalMarker(kRequired, force.apply(*m_requiredCapacity), QStringLiteral("required"), palette::kRed);
    top = std::max(top, force.apply(*m_requiredCapacity));
  }
  rescale();
  setAxisScale(QwtPlot::yLeft, 0.0, top > 0.0 ? 1.25 * top : 1.0);
  setAxisScale(QwtPlot::xBottom, std::min(0.0, n > 0 ? points.front().days : 0.0) - 0.5, std::max(1.0, last) + 1.0);
  const QString pile = QString::fromStdString(m_pileName);
  if (m_compact)  // broken into lines as wide as the dock
    setBoldTitle(*this, QStringLiteral("Pile %1: %2").arg(pile, compactSetupText()), TitleSize::Compact, true);
  else
    setBoldTitle(*this, QStringLiteral("Pile %1: set-up\n%2").arg(pile, setupText()));
  updateLegend();
  replot();
}

}  // namespace dm
