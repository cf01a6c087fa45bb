#include "widgets/ResultsTableView.h"

#include <cmath>
#include <iterator>
#include <vector>

#include <QHeaderView>

#include "units/DisplayUnit.h"

namespace dm {

namespace {
using units::Quantity;
constexpr Quantity kColumns[] = {Quantity::Length,       Quantity::Force,          Quantity::Force,
                                 Quantity::Force,        Quantity::ForcePerLength, Quantity::SkinFriction,
                                 Quantity::SmithDamping, Quantity::SmallLength};
const char* const kNames[] = {"depth",   "R_u",  "force in pile at R_u", "sum of R_u", "R_u per length", "R_u per area",
                              "Smith J", "quake"};

QString number(double si, Quantity q, units::System system, int digits = 2) {
  if (!std::isfinite(si)) return QStringLiteral("\u2014");
  return QString::number(si / units::DisplayUnit::of(q).factor(system), 'f', digits);
}
}  // namespace

ResultsTableView::ResultsTableView(QWidget* parent) : QTableWidget(parent) {
  setObjectName(QStringLiteral("resultsTable"));
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  verticalHeader()->setVisible(false);
  redraw();
}

void ResultsTableView::setUnitSystem(units::System system) {
  m_system = system;
  redraw();
}

void ResultsTableView::setTable(const ResultsTable& table) {
  m_table = table;
  redraw();
}

void ResultsTableView::clearTable() { setTable(ResultsTable{}); }

void ResultsTableView::redraw() {
  const int columns = 1 + static_cast<int>(std::size(kColumns));
  setColumnCount(columns);
  QStringList header{QStringLiteral("element")};
  for (std::size_t c = 0; c < std::size(kColumns); ++c)
    header << QStringLiteral("%1 (%2)").arg(QString::fromLatin1(kNames[c]),
                                            QString::fromLatin1(units::DisplayUnit::of(kColumns[c]).label(m_system)));
  setHorizontalHeaderLabels(header);
  const ResultsTable::Totals& t = m_table.totals();
  struct Total {
    QString name;
    double value;
    Quantity q;
  };
  const std::vector<Total> totals =
      m_table.empty()
          ? std::vector<Total>{}
          : std::vector<Total>{{QStringLiteral("R_u total"), t.ultimate_N, Quantity::Force},
                               {QStringLiteral("R_s shaft"), t.shaft_N, Quantity::Force},
                               {QStringLiteral("R_b toe"), t.toe_N, Quantity::Force},
                               {QStringLiteral("J_s shaft Smith"), t.smithShaft_spm, Quantity::SmithDamping},
                               {QStringLiteral("J_t toe Smith"), t.smithToe_spm, Quantity::SmithDamping},
                               {QStringLiteral("J_c shaft Case"), t.caseShaft, Quantity::None},
                               {QStringLiteral("J_c toe Case"), t.caseToe, Quantity::None},
                               {QStringLiteral("J_c total Case"), t.caseTotal, Quantity::None},
                               {QStringLiteral("Q_s shaft quake"), t.quakeShaft_m, Quantity::SmallLength},
                               {QStringLiteral("Q_t toe quake"), t.quakeToe_m, Quantity::SmallLength},
                               {QStringLiteral("max displacement"), t.maxDisplacement_m, Quantity::SmallLength},
                               {QStringLiteral("final displacement"), t.finalDisplacement_m, Quantity::SmallLength}};
  const int rows = static_cast<int>(m_table.rows().size());
  setRowCount(rows + static_cast<int>(totals.size()));
  for (int r = 0; r < rows; ++r) {
    const ResultsTable::Row& e = m_table.rows()[static_cast<std::size_t>(r)];
    const double values[] = {e.depth_m,       e.ultimate_N, e.pileForce_N,      e.runningSum_N,
                             e.perLength_Npm, e.perArea_Pa, e.smithDamping_spm, e.quake_m};
    setItem(r, 0, new QTableWidgetItem(e.toe ? QStringLiteral("toe") : QString::number(e.index)));
    for (std::size_t c = 0; c < std::size(kColumns); ++c) {
      auto* item = new QTableWidgetItem(number(values[c], kColumns[c], m_system, c == 6 ? 3 : 2));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      setItem(r, static_cast<int>(c) + 1, item);
    }
  }
  for (std::size_t k = 0; k < totals.size(); ++k) {
    const int r = rows + static_cast<int>(k);
    setItem(r, 0, new QTableWidgetItem(totals[k].name));
    const char* label = units::DisplayUnit::of(totals[k].q).label(m_system);
    auto* item = new QTableWidgetItem(number(totals[k].value, totals[k].q, m_system, 3) + QStringLiteral(" ") +
                                      QString::fromLatin1(label));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    setItem(r, 1, item);
  }
}

}  // namespace dm
