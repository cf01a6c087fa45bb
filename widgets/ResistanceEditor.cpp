#include "widgets/ResistanceEditor.h"

#include <cmath>
#include <tuple>
#include <vector>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableView>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "widgets/EditEffectsCommand.h"
#include "widgets/EditResistanceCommand.h"
#include "widgets/EffectsPanel.h"
#include "widgets/InspectionSession.h"
#include "widgets/Palette.h"
#include "widgets/ResistanceBarChart.h"

namespace dm {

namespace {

double forceUnit(units::System s) { return s == units::System::US ? units::kip : units::kN; }
QString forceLabel(units::System s) { return s == units::System::US ? QStringLiteral("kip") : QStringLiteral("kN"); }

QLabel* valueLabel(const QString& name) {
  auto* label = new QLabel;
  label->setObjectName(name);
  label->setTextFormat(Qt::RichText);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setWordWrap(true);  // the column under the chart is narrow at 1366 x 768: wrap, never cut
  return label;
}

}  // namespace

ResistanceEditor::ResistanceEditor(QWidget* parent)
    : QWidget(parent), m_session(new InspectionSession(this)), m_model(new ResistanceTableModel(m_session, this)) {
  m_undo = m_session->undoStack()->createUndoAction(this, tr("&Undo"));
  m_undo->setShortcut(QKeySequence::Undo);
  m_redo = m_session->undoStack()->createRedoAction(this, tr("&Redo"));
  m_redo->setShortcut(QKeySequence::Redo);

  m_table = new QTableView;
  m_table->setModel(m_model);
  m_table->setSelectionBehavior(QAbstractItemView::SelectItems);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  // + and - are nudges, so typing does not start an edit; F2 or a double click do. A click on the cell that
  // is already current does not (issue #20): it opened an editor, and the next "+" typed a plus sign.
  m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  // fitColumns(): each column at least its header ("Damping d" / "(kN\u00B7s/m)") and values, the rest shared;
  // stretched alike, the damping header was cut at 1366 x 768 (issue #20 item 17).
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  m_table->viewport()->installEventFilter(this);
  connect(m_model, &QAbstractItemModel::headerDataChanged, this, &ResistanceEditor::fitColumns);
  connect(m_model, &QAbstractItemModel::modelReset, this, &ResistanceEditor::fitColumns);
  m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->installEventFilter(this);
  m_table->setToolTip(
      tr("+ / \u2212: change the current value by 5 %, Ctrl + / \u2212 by 1 %; F2 or double click to type"));

  m_chart = new ResistanceBarChart;
  connect(m_chart, &ResistanceBarChart::ultimateEditRequested, this, [this](int e, double s0) {
    m_session->dragUltimate(e, s0);
    selectElement(e);
  });
  connect(m_chart, &ResistanceBarChart::elementClicked, this, &ResistanceEditor::selectElement);
  connect(m_table->selectionModel(), &QItemSelectionModel::currentChanged, this,
          [this](const QModelIndex& current) { m_chart->setSelectedElement(current.isValid() ? current.row() : -1); });

  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(m_table, 1);
  // Five element rows at least, whatever the panels below need (issue #20: one row at 1366 x 768).
  m_table->setMinimumHeight(m_table->horizontalHeader()->sizeHint().height() +
                            5 * m_table->verticalHeader()->defaultSectionSize() + 2 * m_table->frameWidth());
  leftLayout->addWidget(buildMovePanel());
  leftLayout->addWidget(buildQualityPanel());
  // The effects start closed and scroll when open (EffectsPanel): open, their nine rows left the element
  // table a single row at 1366 x 768 (issue #20, screen sizes).
  m_effects = new EffectsPanel(m_session);
  leftLayout->addWidget(m_effects);

  auto* splitter = new QSplitter(Qt::Horizontal);
  splitter->addWidget(left);
  splitter->addWidget(m_chart);
  splitter->setStretchFactor(0, 3);  // the table and the panels need the width; the chart less
  splitter->setStretchFactor(1, 2);
  splitter->setSizes({3000, 2000});  // scaled to the width it gets when shown
  splitter->setChildrenCollapsible(false);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildToolbar());
  layout->addWidget(splitter, 1);

  connect(m_session, &InspectionSession::solutionChanged, this, [this] {
    refreshChart();
    refreshResults();
    fitColumns();  // a value may have grown a digit
    Q_EMIT solutionEdited();
  });
  connect(m_session, &InspectionSession::lockChanged, this, [this] { refreshChart(); });
  connect(m_session, &InspectionSession::blowChanged, this, [this] {
    const int n = m_session->elements();
    m_moveFrom->setRange(1, std::max(1, n));
    m_moveTo->setRange(1, std::max(1, n));
    m_moveFrom->setValue(n);  // data set 12: from the toe region upwards
    m_moveTo->setValue(n - 1);
    refreshChart();
    refreshResults();
    fitColumns();
  });
  setUnitSystem(units::System::SI);
  refreshResults();
}

ResistanceEditor::~ResistanceEditor() = default;

void ResistanceEditor::setUnitsChoiceVisible(bool visible) {
  m_unitsLabel->setVisible(visible);
  m_unitsBox->setVisible(visible);
}

void ResistanceEditor::useUndoActions(QAction* undo, QAction* redo) {
  m_undo->setShortcut(QKeySequence());
  m_redo->setShortcut(QKeySequence());
  // The buttons keep their short text (the action's "Undo Match (auto)" would widen the tool row); the
  // tooltip names the step.
  for (auto [button, action, text] :
       {std::tuple{m_undoButton, undo, tr("&Undo")}, std::tuple{m_redoButton, redo, tr("&Redo")}}) {
    button->removeAction(button->defaultAction());
    button->setText(text);
    connect(button, &QToolButton::clicked, action, &QAction::trigger);
    auto follow = [button = button, action = action] {
      button->setEnabled(action->isEnabled());
      button->setToolTip(action->text().remove(QLatin1Char('&')));
    };
    connect(action, &QAction::changed, button, follow);
    follow();
  }
}

int ResistanceEditor::lastEditMergeKey() const {
  const QUndoStack* stack = m_session->undoStack();
  const QUndoCommand* last = stack->index() > 0 ? stack->command(stack->index() - 1) : nullptr;
  if (const auto* r = dynamic_cast<const EditResistanceCommand*>(last))
    return r->mergeKey() < 0 ? -1 : 2 * r->mergeKey();
  if (const auto* e = dynamic_cast<const EditEffectsCommand*>(last))
    return e->mergeKey() < 0 ? -1 : 2 * e->mergeKey() + 1;
  return -1;
}

QString ResistanceEditor::lastEditText() const {
  const QUndoStack* stack = m_session->undoStack();
  return stack->index() > 0 ? stack->command(stack->index() - 1)->text() : tr("Edit resistance");
}

QWidget* ResistanceEditor::buildToolbar() {
  auto* bar = new QWidget;
  auto* h = new QHBoxLayout(bar);
  h->setContentsMargins(0, 0, 0, 0);
  m_unitsLabel = new QLabel(tr("Units:"));
  h->addWidget(m_unitsLabel);
  m_unitsBox = new QComboBox;
  m_unitsBox->addItem(tr("SI (kN, mm, m)"));
  m_unitsBox->addItem(tr("US customary (kip, in, ft)"));
  connect(m_unitsBox, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { setUnitSystem(i == 1 ? units::System::US : units::System::SI); });
  h->addWidget(m_unitsBox);
  h->addSpacing(12);
  h->addWidget(new QLabel(tr("Damping as:")));
  m_dampingBox = new QComboBox;
  m_dampingBox->addItem(tr("coefficient d"));
  m_dampingBox->addItem(tr("Smith J = d/S\u2080"));
  m_dampingBox->addItem(tr("d\u00B7c/EA (thesis)"));
  connect(m_dampingBox, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { setDampingDisplay(static_cast<DampingDisplay>(i)); });
  h->addWidget(m_dampingBox);
  h->addSpacing(12);
  for (QAction* a : {m_undo, m_redo}) {
    auto* button = new QToolButton;
    button->setDefaultAction(a);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    h->addWidget(button);
    (a == m_undo ? m_undoButton : m_redoButton) = button;
  }
  h->addStretch(1);
  auto* hint = new QLabel(tr("+ / \u2212 nudge 5 % (Ctrl 1 %); drag an S\u2080 bar"));
  hint->setStyleSheet(QStringLiteral("color: #555"));
  h->addWidget(hint);
  return bar;
}

QWidget* ResistanceEditor::buildMovePanel() {
  auto* box = new QGroupBox(tr("Move resistance (total S\u2080 kept)"));
  auto* h = new QHBoxLayout(box);
  m_moveAmount = new QDoubleSpinBox;
  m_moveAmount->setRange(0.0, 1.0e5);  // kN or kip; the range sets the box's width
  m_moveAmount->setDecimals(1);
  m_moveAmount->setValue(10.0);
  m_moveFrom = new QSpinBox;
  m_moveTo = new QSpinBox;
  m_moveFrom->setRange(1, 1);
  m_moveTo->setRange(1, 1);
  auto* move = new QPushButton(tr("Move"));
  connect(move, &QPushButton::clicked, this, &ResistanceEditor::onMoveClicked);
  h->addWidget(m_moveAmount);
  m_moveFrom->setToolTip(tr("element to take the resistance from (1 at the top)"));
  m_moveTo->setToolTip(tr("element to put it on"));
  h->addWidget(new QLabel(tr("from")));
  h->addWidget(m_moveFrom);
  h->addWidget(new QLabel(tr("to")));
  h->addWidget(m_moveTo);
  h->addWidget(move);
  m_moveStatus = new QLabel;
  m_moveStatus->setStyleSheet(QStringLiteral("color: #a40000"));
  h->addWidget(m_moveStatus, 1);
  return box;
}

QWidget* ResistanceEditor::buildQualityPanel() {
  auto* box = new QGroupBox(tr("Match (A3.74) and capacity"));
  auto* grid = new QGridLayout(box);
  m_quality = valueLabel(QStringLiteral("mqValue"));
  m_capacity = valueLabel(QStringLiteral("capacityValue"));
  m_shear = valueLabel(QStringLiteral("shearValue"));
  grid->addWidget(new QLabel(tr("Match quality MQ")), 0, 0);
  grid->addWidget(m_quality, 0, 1);
  const char* names[3] = {"E1 [t\u2082, t\u2099\u208B\u2081]", "E2 [t\u2099\u208B\u2081, t\u2099]",
                          "E3 [t\u2099, t_f]"};
  for (int i = 0; i < 3; ++i) {
    m_e[i] = valueLabel(QStringLiteral("e%1Value").arg(i + 1));
    grid->addWidget(new QLabel(tr(names[i])), i + 1, 0);
    grid->addWidget(m_e[i], i + 1, 1);
  }
  grid->addWidget(new QLabel(tr("R\u2092 = S\u2092 + S_p")), 4, 0);
  grid->addWidget(m_capacity, 4, 1);
  grid->addWidget(new QLabel(tr("Toe / shaft S\u2080")), 5, 0);
  grid->addWidget(m_shear, 5, 1);
  m_modelEffects = valueLabel(QStringLiteral("effectsValue"));
  grid->addWidget(new QLabel(tr("Model effects")), 6, 0);
  grid->addWidget(m_modelEffects, 6, 1);
  grid->setColumnStretch(1, 1);
  return box;
}

void ResistanceEditor::setBlow(const BlowSignals& blow, const SoilParameters& soil, double precompression_N,
                               const InspectionModelParams& params) {
  m_session->setBlow(blow, soil, precompression_N, params);
  m_moveStatus->clear();
}

bool ResistanceEditor::hasBlow() const { return m_session->hasBlow(); }

void ResistanceEditor::setUnitSystem(units::System system) {
  m_system = system;
  const int index = system == units::System::US ? 1 : 0;
  if (m_unitsBox->currentIndex() != index) m_unitsBox->setCurrentIndex(index);  // re-enters once, harmless
  m_model->setUnitSystem(system);
  fitColumns();
  m_chart->setUnitSystem(system);
  m_effects->setUnitSystem(system);
  refreshMoveUnits();
  refreshResults();
}

void ResistanceEditor::setDampingDisplay(DampingDisplay mode) {
  const int index = static_cast<int>(mode);
  if (m_dampingBox->currentIndex() != index) m_dampingBox->setCurrentIndex(index);
  m_model->setDampingDisplay(mode);
  fitColumns();
}

const SoilParameters& ResistanceEditor::soil() const { return m_session->soil(); }
const Eigen::VectorXd& ResistanceEditor::computedForce() const { return m_session->model().computedForce(); }
const Eigen::VectorXd& ResistanceEditor::time() const { return m_session->model().time(); }
const ModelEffects& ResistanceEditor::effects() const { return m_session->model().effects(); }
const MatchQuality& ResistanceEditor::quality() const { return m_session->model().quality(); }
double ResistanceEditor::capacity() const { return m_session->model().capacity(); }

bool ResistanceEditor::moveShear(int from, int to, double amount_N) { return m_session->moveShear(from, to, amount_N); }

bool ResistanceEditor::nudgeCurrent(double fraction) {
  const QModelIndex current = m_table->currentIndex();
  if (!current.isValid()) return false;
  const std::optional<ResistanceField> field = ResistanceTableModel::fieldOf(current.column());
  if (!field) return false;
  return m_session->nudge(current.row(), *field, fraction);
}

void ResistanceEditor::selectElement(int e) {
  if (e < 0 || e >= m_model->rowCount()) return;
  const int column = m_table->currentIndex().isValid() ? m_table->currentIndex().column()
                                                       : static_cast<int>(ResistanceTableModel::UltimateColumn);
  m_table->setCurrentIndex(m_model->index(e, column));
  m_chart->setSelectedElement(e);
}

void ResistanceEditor::fitColumns() {
  QHeaderView* header = m_table->horizontalHeader();
  const int n = header->count();
  if (n == 0) return;
  std::vector<int> need(static_cast<std::size_t>(n));
  int total = 0;
  for (int c = 0; c < n; ++c) {
    need[static_cast<std::size_t>(c)] =
        std::max(header->sectionSizeHint(c), static_cast<const QAbstractItemView*>(m_table)->sizeHintForColumn(c));
    total += need[static_cast<std::size_t>(c)];
  }
  // The spare width goes to the value columns, not to the lock's check box.
  const int spare = std::max(0, m_table->viewport()->width() - total);
  const int shared = n > 1 ? spare / (n - 1) : 0;
  for (int c = 0; c < n; ++c)
    header->resizeSection(c, need[static_cast<std::size_t>(c)] + (c == ResistanceTableModel::LockColumn ? 0 : shared));
}

bool ResistanceEditor::eventFilter(QObject* object, QEvent* event) {
  if (object == m_table->viewport() && event->type() == QEvent::Resize) fitColumns();
  if (object == m_table && event->type() == QEvent::KeyPress) {
    const auto* ke = static_cast<QKeyEvent*>(event);
    double sign = 0.0;
    switch (ke->key()) {
      case Qt::Key_Plus:
      case Qt::Key_Equal:
        sign = 1.0;
        break;
      case Qt::Key_Minus:
      case Qt::Key_Underscore:
        sign = -1.0;
        break;
      default:
        break;
    }
    if (sign != 0.0) {
      const double step = ke->modifiers().testFlag(Qt::ControlModifier) ? 0.01 : 0.05;
      nudgeCurrent(sign * step);
      return true;
    }
  }
  return QWidget::eventFilter(object, event);
}

void ResistanceEditor::refreshChart() {
  if (!m_session->hasBlow()) return;
  const InspectionModel& m = m_session->model();
  Eigen::VectorXd depth(m.elements());
  for (int e = 0; e < m.elements(); ++e) depth(e) = m.elementDepth(e);
  m_chart->setElements(depth, m.soil().ultimate_N, m.maxDamping(), m_session->locks());
}

void ResistanceEditor::refreshResults() {
  if (!m_session->hasBlow()) {
    for (QLabel* l : {m_quality, m_e[0], m_e[1], m_e[2], m_capacity, m_shear, m_modelEffects}) l->setText(tr("\u2013"));
    return;
  }
  const InspectionModel& m = m_session->model();
  const MatchQuality& q = m.quality();
  const double f = forceUnit(m_system);
  const QString unit = forceLabel(m_system);
  const int decimals = m_system == units::System::US ? 2 : 1;
  auto force = [&](double v, int extra = 0) { return QString::number(v / f, 'f', decimals + extra); };
  m_quality->setText(QStringLiteral("<b>%1</b>").arg(q.quality, 0, 'f', 4));
  const double e[3] = {q.e1, q.e2, q.e3};
  const double cr[3] = {q.cr1, q.cr2, q.cr3};
  for (int i = 0; i < 3; ++i) {
    const bool ok = std::fabs(e[i]) <= cr[i];
    m_e[i]->setText(QStringLiteral("<b>%1 %2</b> &nbsp; %4 CR%3 %5 &nbsp; <span style='color:%6'>%7</span>")
                        .arg(force(e[i], 1), unit)
                        .arg(i + 1)
                        .arg(ok ? QStringLiteral("\u2264") : QStringLiteral(">"), force(cr[i], 1),
                             (ok ? palette::kEditorMet : palette::kEditorNotMet).name(),
                             ok ? tr("met") : tr("not met")));
  }
  m_capacity->setText(QStringLiteral("<b>%1 %4</b> = %2 + %3 %4")
                          .arg(force(m.capacity()), force(m.shearTotal()), force(m.precompression()), unit));
  const double toe = m.soil().ultimate_N(m.elements() - 1);
  m_shear->setText(QStringLiteral("%1 / %2 %3").arg(force(toe), force(m.shearTotal() - toe), unit));
  m_modelEffects->setText(m.effects().empty() ? tr("none (the thesis's model)")
                                              : QString::fromStdString(m.effects().describe()).toHtmlEscaped());
}

void ResistanceEditor::refreshMoveUnits() { m_moveAmount->setSuffix(QStringLiteral(" ") + forceLabel(m_system)); }

void ResistanceEditor::onMoveClicked() {
  if (!m_session->hasBlow()) return;
  const int from = m_moveFrom->value() - 1;
  const int to = m_moveTo->value() - 1;
  const double amount = m_moveAmount->value() * forceUnit(m_system);
  if (m_session->moveShear(from, to, amount)) {
    m_moveStatus->clear();
    return;
  }
  if (m_session->isLocked(from) || m_session->isLocked(to))
    m_moveStatus->setText(tr("locked element"));
  else if (from == to)
    m_moveStatus->setText(tr("choose two elements"));
  else
    m_moveStatus->setText(tr("element %1 has less than that").arg(from + 1));
}

}  // namespace dm
