#include "widgets/SolutionsPanel.h"

#include <utility>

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
  // Fixed widths from the font for the short columns and the rest for the name: ResizeToContents
  // measured the columns before the results arrived and cut the MQ column to "0..." (1600 x 1000).
  QHeaderView* header = m_table->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::Interactive);
  header->setSectionResizeMode(SolutionListModel::Name, QHeaderView::Stretch);
  const QFontMetrics fm(m_table->font());
  const std::pair<int, const char*> samples[] = {{SolutionListModel::Compare, "Overlay"},
                                                 {SolutionListModel::Method, "Method"},
                                                 {SolutionListModel::Capacity, "R_o (kip)  "},
                                                 {SolutionListModel::Quality, "0.00000"}};
  for (const auto& [column, sample] : samples)
    header->resizeSection(column, fm.horizontalAdvance(QString::fromLatin1(sample)) + 3 * fm.averageCharWidth());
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

void SolutionsPanel::updateButtons() {
  const int row = currentRow();
  const bool has = row >= 0 && row < m_model->rowCount();
  m_duplicate->setEnabled(has);
  m_rename->setEnabled(has);
  m_delete->setEnabled(has);
  m_preferred->setEnabled(has && !m_model->solutions()[static_cast<std::size_t>(row)].preferred);
}

}  // namespace dm
