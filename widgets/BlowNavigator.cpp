#include "widgets/BlowNavigator.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace dm {

BlowNavigator::BlowNavigator(QWidget* parent) : QWidget(parent) {
  m_model = new BlowListModel(this);
  m_table = new QTableView;
  m_table->setModel(m_model);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  // Several rows for a project report of the selected blows (issue #20); the current row is the blow shown.
  m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->verticalHeader()->setVisible(false);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->setAlternatingRowColors(true);
  m_table->setColumnHidden(BlowListModel::Depth, true);
  connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& now, const QModelIndex&) {
            if (!now.isValid() || now.row() == m_current) return;
            m_current = now.row();
            updateButtons();
            Q_EMIT blowSelected(m_current);
          });

  m_previous = new QPushButton(QStringLiteral("\u25C0 Previous"));
  m_previous->setToolTip(QStringLiteral("Previous blow (PgUp, Alt+Left)"));
  m_next = new QPushButton(QStringLiteral("Next \u25B6"));
  m_next->setToolTip(QStringLiteral("Next blow (PgDown, Alt+Right)"));
  m_matchAll = new QPushButton(QStringLiteral("Match all"));
  m_matchAll->setToolTip(QStringLiteral("Match every blow in order, each starting from the previous blow's solution"));
  m_cancel = new QPushButton(QStringLiteral("Cancel"));
  connect(m_previous, &QPushButton::clicked, this, [this] { previous(); });
  connect(m_next, &QPushButton::clicked, this, [this] { next(); });
  connect(m_matchAll, &QPushButton::clicked, this, &BlowNavigator::matchAllRequested);
  connect(m_cancel, &QPushButton::clicked, this, &BlowNavigator::cancelRequested);
  m_progress = new QProgressBar;
  m_progress->setRange(0, 1000);
  m_progress->setTextVisible(false);
  m_progress->setVisible(false);
  m_status = new QLabel;
  m_status->setObjectName(QStringLiteral("batchStatus"));

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_previous);
  buttons->addWidget(m_next);
  buttons->addStretch(1);
  buttons->addWidget(m_matchAll);
  buttons->addWidget(m_cancel);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_table, 1);
  layout->addLayout(buttons);
  layout->addWidget(m_progress);
  layout->addWidget(m_status);
  updateButtons();
}

void BlowNavigator::setBlows(std::vector<BlowSummary> blows) {
  const int keep = m_current;
  m_model->setBlows(std::move(blows));
  m_table->setColumnHidden(BlowListModel::Depth, !m_model->hasDepths());  // a project's blows have no depth
  // A site's blows (those with depths) are listed with R_o and MQ alone: an empty max D column pushed the depth
  // out of the 1366 px screen's dock. A project's keeps the column, to be filled as its blows are matched.
  m_table->setColumnHidden(BlowListModel::MaxDamping, m_model->hasDepths() && !m_model->hasMaxDamping());
  m_current = -1;
  setCurrent(keep < m_model->rowCount() ? keep : -1);
}

void BlowNavigator::setUnitSystem(units::System system) { m_model->setUnitSystem(system); }

void BlowNavigator::setCurrent(int index) {
  m_current = index >= 0 && index < m_model->rowCount() ? index : -1;
  const QSignalBlocker block(m_table->selectionModel());
  if (m_current < 0) {
    m_table->selectionModel()->clear();
  } else {
    const QModelIndex i = m_model->index(m_current, 0);
    m_table->selectionModel()->setCurrentIndex(i, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    m_table->scrollTo(i);
  }
  m_table->viewport()->update();
  updateButtons();
}

std::vector<int> BlowNavigator::selectedBlows() const {
  std::vector<int> rows;
  for (const QModelIndex& i : m_table->selectionModel()->selectedRows()) rows.push_back(i.row());
  std::sort(rows.begin(), rows.end());
  return rows;
}

void BlowNavigator::selectBlows(const std::vector<int>& rows) {
  const QSignalBlocker block(m_table->selectionModel());
  QItemSelection selection;
  for (int r : rows)
    if (r >= 0 && r < m_model->rowCount()) selection.select(m_model->index(r, 0), m_model->index(r, 0));
  m_table->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void BlowNavigator::select(int index) {
  setCurrent(index);
  Q_EMIT blowSelected(m_current);
}

bool BlowNavigator::next() {
  if (!m_navigation || m_current + 1 >= m_model->rowCount()) return false;
  select(m_current + 1);
  return true;
}

bool BlowNavigator::previous() {
  if (!m_navigation || m_current <= 0) return false;
  select(m_current - 1);
  return true;
}

void BlowNavigator::setBatchProgress(bool running, int done, int total, double fraction) {
  m_running = running;
  m_progress->setVisible(running);
  m_progress->setValue(static_cast<int>(std::lround(1000.0 * std::clamp(fraction, 0.0, 1.0))));
  m_status->setText(running ? QStringLiteral("Matching blow %1 of %2\u2026").arg(done + 1).arg(total)
                            : (total > 0 ? QStringLiteral("%1 of %2 blows matched.").arg(done).arg(total) : QString()));
  updateButtons();
}

void BlowNavigator::setNavigationEnabled(bool enabled) {
  m_navigation = enabled;
  m_table->setEnabled(enabled);
  updateButtons();
}

void BlowNavigator::updateButtons() {
  const int n = m_model->rowCount();
  m_previous->setEnabled(m_navigation && m_current > 0);
  m_next->setEnabled(m_navigation && m_current + 1 < n);
  m_matchAll->setEnabled(m_navigation && !m_running && n > 0);
  m_cancel->setEnabled(m_running);
}

}  // namespace dm
