#include "widgets/GapSummaryTable.h"

#include <cmath>
#include <utility>

#include <QHeaderView>
#include <QTableWidgetItem>

#include "widgets/ViewUnits.h"

namespace dm {

namespace {

//! "-62.0 %" relative change from \p before to \p after of magnitudes; "" when before is zero.
QString relativeChange(double before, double after) {
  if (!(std::fabs(before) > 0.0)) return {};
  return QStringLiteral("%1 %").arg(100.0 * (std::fabs(after) - std::fabs(before)) / std::fabs(before), 0, 'f', 1);
}

}  // namespace

QString windowCaption(const DisagreementWindow& window, units::System system) {
  switch (window.region) {
    case WindowRegion::Signals:
      return QObject::tr("impact: signals");
    case WindowRegion::Skin: {
      const ViewUnits u(system);
      return QObject::tr("skin at %1 %2").arg(window.depth_m / u.depth, 0, 'f', 1).arg(u.depthName);
    }
    case WindowRegion::Toe:
      return QObject::tr("toe (2L/c)");
    case WindowRegion::Unloading:
      return QObject::tr("unloading");
  }
  return {};
}

GapSummaryTable::GapSummaryTable(QWidget* parent) : QTableWidget(parent) {
  setColumnCount(kColumnCount);
  setHorizontalHeaderLabels({tr("Before"), tr("After"), tr("Change")});
  horizontalHeaderItem(kBefore)->setToolTip(tr("The base model (the thesis's soil model, method auto)"));
  horizontalHeaderItem(kAfter)->setToolTip(tr("The base model with the chosen effects, refitted"));
  setWordWrap(false);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionMode(QAbstractItemView::NoSelection);
  setAlternatingRowColors(true);
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  horizontalHeader()->setMinimumSectionSize(72);  // three values beside the names in a docked view (~470 px)
  verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  verticalHeader()->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
}

void GapSummaryTable::setDiagnosis(std::shared_ptr<const Diagnosis> diagnosis) {
  m_diagnosis = std::move(diagnosis);
  rebuild();
}

void GapSummaryTable::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  rebuild();
}

QString GapSummaryTable::cellText(int row, int column) const {
  const QTableWidgetItem* it = item(row, column);
  return it ? it->text() : QString();
}

void GapSummaryTable::setRow(int row, const QString& title, const QString& before, const QString& after,
                             const QString& change, const QString& tip) {
  auto* header = new QTableWidgetItem(title);
  header->setToolTip(tip.isEmpty() ? title : tip);
  setVerticalHeaderItem(row, header);
  const QString texts[kColumnCount] = {before, after, change};
  for (int c = 0; c < kColumnCount; ++c) {
    auto* it = new QTableWidgetItem(texts[c]);
    it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    if (!tip.isEmpty()) it->setToolTip(tip);
    setItem(row, c, it);
  }
}

void GapSummaryTable::rebuild() {
  clearContents();
  if (!m_diagnosis) {
    setRowCount(0);
    return;
  }
  const Diagnosis& d = *m_diagnosis;
  const ViewUnits u(m_system);
  setRowCount(kFirstWindowRow + static_cast<int>(d.windowResiduals.size()));
  setRow(kRowQuality, tr("Match quality MQ"), QString::number(d.baselineQuality(), 'f', 4),
         QString::number(d.finalQuality(), 'f', 4), relativeChange(d.baselineQuality(), d.finalQuality()),
         tr("Mean |measured \u2212 computed| force over [t_m, t_f] as a fraction of the peak force"));
  const MatchQuality& b = d.baseline.quality;
  const MatchQuality& a = d.final.quality;
  const double e0[3] = {b.e1, b.e2, b.e3};
  const double e1[3] = {a.e1, a.e2, a.e3};
  const double cr[3] = {b.cr1, b.cr2, b.cr3};
  const char* spans[3] = {"t_2 \u2013 t_n\u22121", "t_n\u22121 \u2013 t_n", "t_n \u2013 t_f"};
  for (int k = 0; k < 3; ++k)
    setRow(
        kRowE1 + k, tr("E%1 (limit CR%1 = %2)").arg(k + 1).arg(u.forceText(cr[k])), u.forceText(e0[k]),
        u.forceText(e1[k]), relativeChange(e0[k], e1[k]),
        tr("Mean Error Delta over %1 (A3.74); met when |E%2| \u2264 CR%2").arg(QString::fromUtf8(spans[k])).arg(k + 1));
  setRow(kRowCapacity, tr("Capacity R_o"), u.forceText(d.baseline.capacity(), 0), u.forceText(d.final.capacity(), 0),
         relativeChange(d.baseline.capacity(), d.final.capacity()), tr("R_o = S_o + S_p (A3.7)"));
  // The split as well: a missing effect can leave R_o right with the resistance in the wrong place.
  setRow(kRowShaft, tr("Shaft share of R_o"), u.forceText(d.baseline.shaftCapacity(), 0),
         u.forceText(d.final.shaftCapacity(), 0), relativeChange(d.baseline.shaftCapacity(), d.final.shaftCapacity()),
         tr("R_o less the toe's share"));
  setRow(kRowToe, tr("Toe share of R_o"), u.forceText(d.baseline.toeCapacity(), 0),
         u.forceText(d.final.toeCapacity(), 0), relativeChange(d.baseline.toeCapacity(), d.final.toeCapacity()),
         tr("The toe's S0 with its share of S_p"));
  for (std::size_t w = 0; w < d.windowResiduals.size(); ++w) {
    const WindowResidual& r = d.windowResiduals[w];
    setRow(kFirstWindowRow + static_cast<int>(w),
           tr("W%1 %2: mean |error|").arg(w + 1).arg(windowCaption(r.window, m_system)), u.forceText(r.meanAbsBefore_N),
           u.forceText(r.meanAbsAfter_N), relativeChange(r.meanAbsBefore_N, r.meanAbsAfter_N),
           tr("%1 to %2 ms: %3")
               .arg(r.window.from_s / units::ms, 0, 'f', 2)
               .arg(r.window.to_s / units::ms, 0, 'f', 2)
               .arg(QString::fromStdString(r.window.meaning)));
  }
}

}  // namespace dm
