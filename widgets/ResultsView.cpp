#include "widgets/ResultsView.h"

#include <cmath>
#include <optional>

#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/ViewUnits.h"

namespace dm {

namespace {
const char* const kLabels[ResultsView::RowCount] = {
    "Solution",
    "R_o = S_o + S_p",
    "Capacity range",
    "S_p (precompression)",
    "Toe",
    "Toe S_o range",
    "Shaft",
    "Shaft S_o range",
    "max D (damping)",
    "MQ (match quality)",
    "E1 (limit CR1)",
    "E2 (limit CR2)",
    "E3 (limit CR3)",
    "Phase I",
    "Phase II",
    "Phase IIA",
    "Phase III S_o",
    "Phase III max D",
    "Case RSP",
    "Data quality",
};
const QString kDash = QStringLiteral("\u2014");
}  // namespace

ResultsView::ResultsView(QWidget* parent) : QWidget(parent) {
  m_table = new QTableWidget(RowCount, 2);
  m_table->setHorizontalHeaderLabels({QStringLiteral("Quantity"), QStringLiteral("Value")});
  m_table->verticalHeader()->setVisible(false);
  m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setSelectionMode(QAbstractItemView::NoSelection);
  m_table->setAlternatingRowColors(true);
  for (int r = 0; r < RowCount; ++r) {
    m_table->setItem(r, 0, new QTableWidgetItem(QString::fromUtf8(kLabels[r])));
    auto* value = new QTableWidgetItem(kDash);
    value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_table->setItem(r, 1, value);
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_table);
  redraw();
}

void ResultsView::setSolution(const std::optional<Solution>& solution) {
  m_solution = solution;
  redraw();
}

void ResultsView::setPhases(const std::optional<PhaseSummary>& phases, double jc) {
  m_phases = phases;
  m_jc = jc;
  redraw();
}

void ResultsView::setDataQuality(const QString& status, const QString& tip) {
  m_quality = status;
  m_qualityTip = tip;
  redraw();
}

void ResultsView::setUnitSystem(units::System system) {
  m_system = system;
  redraw();
}

QString ResultsView::text(Row row) const { return m_table->item(row, 1)->text(); }
QString ResultsView::label(Row row) const { return m_table->item(row, 0)->text(); }

QString ResultsView::force(double n) const {
  return ViewUnits(m_system).forceText(n, m_system == units::System::US ? 1 : 0);  // no "-0 kN"
}

QString ResultsView::optionalForce(double n) const { return std::isfinite(n) ? force(n) : kDash; }

void ResultsView::set(Row row, const QString& value, const QString& tip) {
  QTableWidgetItem* item = m_table->item(row, 1);
  item->setText(value);
  item->setToolTip(tip);
}

void ResultsView::redraw() {
  if (m_solution) {
    const Solution& s = *m_solution;
    set(SolutionName, QString::fromStdString(s.name.empty() ? s.method : s.name), QString::fromStdString(s.method));
    set(Capacity, force(s.capacity()));
    // A range is known only where near-equivalent matches were searched (the automatic match); the
    // thesis routine and edits by inspection have none, and a zero-width "range" would claim a certainty
    // no search gave.
    // The toe and shaft ranges are those of the dynamic shear S_o (S_p excluded, as toe_range_N in the
    // match JSON and the report), so the best S_o is shown beside them: the Toe row above adds S_p's share.
    auto setRange = [&](Row row, const std::array<double, 2>& r, const QString& what, std::optional<double> best) {
      const bool known = Solution::knownRange(r);
      QString text = known ? QStringLiteral("%1 \u2013 %2").arg(force(r[0]), force(r[1])) : kDash;
      if (known && best) text += QStringLiteral(" (S_o %1)").arg(force(*best));
      set(row, text,
          known ? what + QStringLiteral(" over near-equivalent matches")
                : QStringLiteral("not computed for this solution (only the automatic match searches a range)"));
    };
    setRange(CapacityRange, s.capacityRange_N, QStringLiteral("R_o"), std::nullopt);
    set(Precompression, force(s.precompression_N));
    set(Toe, force(s.toeCapacity()), QStringLiteral("static toe capacity (dynamic toe plus its share of S_p)"));
    setRange(ToeRange, s.toeRange_N, QStringLiteral("toe S_o (S_p excluded)"), s.toe());
    set(Shaft, force(s.shaftCapacity()));
    setRange(ShaftRange, s.shaftRange_N, QStringLiteral("shaft S_o (S_p excluded)"), s.shaft());
    set(MaxDamping, force(s.maxDamping_N));
    set(Quality, QString::number(s.quality.quality, 'f', 4));
    const MatchQuality& q = s.quality;
    const double e[3] = {q.e1, q.e2, q.e3};
    const double cr[3] = {q.cr1, q.cr2, q.cr3};
    for (int k = 0; k < 3; ++k) {
      const bool ok = std::abs(e[k]) <= cr[k];
      set(static_cast<Row>(E1 + k),
          QStringLiteral("%1 (%2) %3")
              .arg(force(e[k]), force(cr[k]), ok ? QStringLiteral("\u2713") : QStringLiteral("\u2717")),
          QStringLiteral("mean Error Delta in the window (A3.74); the limit is in brackets"));
    }
  } else {
    for (int r = SolutionName; r <= E3; ++r) set(static_cast<Row>(r), kDash);
  }
  if (m_phases) {
    const PhaseSummary& p = *m_phases;
    const QString na = QStringLiteral("does not apply to this record");
    set(PhaseI, optionalForce(p.phaseI_N), std::isfinite(p.phaseI_N) ? QString() : na);
    set(PhaseII, optionalForce(p.phaseII_N), std::isfinite(p.phaseII_N) ? QString() : na);
    set(PhaseIIA, optionalForce(p.phaseIIA_N), std::isfinite(p.phaseIIA_N) ? QString() : na);
    set(PhaseIII, optionalForce(p.phaseIII_shear_N), std::isfinite(p.phaseIII_shear_N) ? QString() : na);
    set(PhaseIIIDamping, optionalForce(p.phaseIII_maxDamping_N),
        std::isfinite(p.phaseIII_maxDamping_N) ? QString() : na);
    set(Case,
        std::isfinite(p.caseRsp_N) ? QStringLiteral("%1 (J_c = %2)").arg(force(p.caseRsp_N)).arg(m_jc, 0, 'f', 2)
                                   : kDash,
        std::isfinite(p.caseRsp_N) ? QString() : na);
  } else {
    for (int r = PhaseI; r <= Case; ++r) set(static_cast<Row>(r), kDash);
  }
  set(DataQuality, m_quality.isEmpty() ? kDash : m_quality, m_qualityTip);
}

}  // namespace dm
