#include "widgets/SolutionsPanel.h"

#include <algorithm>
#include <utility>

#include <QEvent>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace dm {

SolutionsPanel::SolutionsPanel(QWidget* parent) : QWidget(parent) {
  m_model = new SolutionListModel(this);
  m_table = new QTableView;
  m_table->setModel(m_model);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  m_table->verticalHeader()->setVisible(false);
  // The short columns are fitted by fitColumns() whenever rows or values change and the name takes the
  // rest: ResizeToContents measured before the results arrived and cut the MQ column to "0..." (1600 x 1000).
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  m_table->horizontalHeader()->setSectionResizeMode(SolutionListModel::Name, QHeaderView::Stretch);
  for (auto signal : {&QAbstractItemModel::rowsInserted, &QAbstractItemModel::rowsRemoved})
    connect(m_model, signal, this, &SolutionsPanel::fitColumns);
  connect(m_model, &QAbstractItemModel::modelReset, this, &SolutionsPanel::fitColumns);
  connect(m_model, &QAbstractItemModel::dataChanged, this, &SolutionsPanel::fitColumns);
  connect(m_model, &QAbstractItemModel::headerDataChanged, this, &SolutionsPanel::fitColumns);
  fitColumns();
  connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& now, const QModelIndex&) {
            updateButtons();
            Q_EMIT currentSolutionChanged(now.isValid() ? now.row() : -1);
          });
  connect(m_model, &SolutionListModel::solutionsEdited, this, [this] {
    updateButtons();
    Q_EMIT solutionsEdited();
  });
  connect(m_model, &SolutionListModel::compareChanged, this, [this] { Q_EMIT compareRequested(m_model->compared()); });

  m_duplicate = new QPushButton(QStringLiteral("Duplicate"));
  m_duplicate->setToolTip(QStringLiteral("Copy the solution to edit it by inspection"));
  m_rename = new QPushButton(QStringLiteral("Rename\u2026"));
  m_delete = new QPushButton(QStringLiteral("Delete"));
  m_preferred = new QPushButton(QStringLiteral("\u2605 Preferred"));
  m_preferred->setToolTip(QStringLiteral("Report this solution's capacity for the blow"));
  connect(m_duplicate, &QPushButton::clicked, this, [this] {
    const int row = m_model->duplicate(currentRow());
    if (row >= 0) setCurrentRow(row);
  });
  connect(m_rename, &QPushButton::clicked, this, &SolutionsPanel::renameWithDialog);
  connect(m_delete, &QPushButton::clicked, this, [this] {
    const int row = currentRow();
    if (row < 0) return;
    const auto answer = QMessageBox::question(
        this, QStringLiteral("Delete solution"),
        QStringLiteral("Delete the solution \u201C%1\u201D?")
            .arg(QString::fromStdString(m_model->solutions()[static_cast<std::size_t>(row)].name)));
    if (answer == QMessageBox::Yes) m_model->remove(row);
  });
  connect(m_preferred, &QPushButton::clicked, this, [this] { m_model->setPreferred(currentRow()); });

  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {m_duplicate, m_rename, m_delete, m_preferred}) buttons->addWidget(b);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_table, 1);
  layout->addLayout(buttons);
  updateButtons();
}

void SolutionsPanel::setSolutions(std::vector<ProjectSolution> solutions) {
  int current = static_cast<int>(solutions.size()) - 1;
  for (std::size_t k = 0; k < solutions.size(); ++k)
    if (solutions[k].preferred) current = static_cast<int>(k);
  m_model->setSolutions(std::move(solutions));
  setCurrentRow(current);
  updateButtons();
}

void SolutionsPanel::setUnitSystem(units::System system) { m_model->setUnitSystem(system); }

int SolutionsPanel::currentRow() const {
  const QModelIndex i = m_table->selectionModel()->currentIndex();
  return i.isValid() ? i.row() : -1;
}

void SolutionsPanel::setCurrentRow(int row) {
  if (row < 0 || row >= m_model->rowCount()) {
    m_table->selectionModel()->clear();
    Q_EMIT currentSolutionChanged(-1);
    return;
  }
  const QModelIndex i = m_model->index(row, SolutionListModel::Name);
  if (m_table->selectionModel()->currentIndex().row() == row) {
    Q_EMIT currentSolutionChanged(row);  // e.g. the list was replaced: the row holds another solution
    return;
  }
  m_table->selectionModel()->setCurrentIndex(i, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void SolutionsPanel::renameWithDialog() {
  const int row = currentRow();
  if (row < 0) return;
  bool ok = false;
  const QString old = QString::fromStdString(m_model->solutions()[static_cast<std::size_t>(row)].name);
  const QString name = QInputDialog::getText(this, QStringLiteral("Rename solution"), QStringLiteral("Name:"),
                                             QLineEdit::Normal, old, &ok);
  if (ok && !m_model->rename(row, name))
    QMessageBox::warning(this, QStringLiteral("Rename solution"),
                         QStringLiteral("The name must be non-empty and differ from the blow's other solutions."));
}

void SolutionsPanel::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::FontChange) fitColumns();
}

void SolutionsPanel::fitColumns() {
  QHeaderView* header = m_table->horizontalHeader();
  // Widest of the header, the rows and a typical value (the rows are measured only when shown).
  const QFontMetrics fm(m_table->font());
  const int pad = 3 * fm.averageCharWidth();
  const std::pair<int, QString> typical[] = {{SolutionListModel::Compare, QString()},
                                             {SolutionListModel::Method, QString()},  // the rows' own methods
                                             {SolutionListModel::Capacity, QStringLiteral("99999")},
                                             {SolutionListModel::Quality, QStringLiteral("0.0000")}};
  for (const auto& [column, sample] : typical) {
    const int w = std::max({header->sectionSizeHint(column),
                            static_cast<const QAbstractItemView*>(m_table)->sizeHintForColumn(column),
                            fm.horizontalAdvance(sample) + pad});
    if (header->sectionSize(column) != w) header->resizeSection(column, w);
  }
}

void SolutionsPanel::updateButtons() {
  const int row = currentRow();
  const bool has = row >= 0 && row < m_model->rowCount();
  m_duplicate->setEnabled(has);
  m_rename->setEnabled(has);
  m_delete->setEnabled(has);
  m_preferred->setEnabled(has && !m_model->solutions()[static_cast<std::size_t>(row)].preferred);
}

}  // namespace dm
