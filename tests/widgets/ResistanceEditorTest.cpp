// The "fit by inspection" resistance editor (issue 4 §5) on the bundled slow-rise record (like thesis data
// set 12), starting from the automatic N = 10 solution as the thesis workflow does.
//
// Element numbering: the table labels rows 1..n from the top (thesis numbering); the API is 0-based. The
// issue's "element 9" is read as 0-based index 9, i.e. thesis element 10, the toe: in the automatic
// solution of this record only the toe carries more than 35 kN (thesis element 9 has about 16 kN), so it
// is the one element whose S0 can drop by 35 kN. The test asserts that premise.

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPixmap>
#include <QTableView>
#include <QUndoStack>

#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "units/Units.h"
#include "widgets/InspectionSession.h"
#include "widgets/ResistanceBarChart.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/ResistanceTableModel.h"

namespace {

using dm::ResistanceEditor;
using dm::ResistanceTableModel;

constexpr int kEdited = 9;  // see the file comment

struct Toledo {
  dm::BlowSignals blow;
  dm::SoilParameters automatic;
};

const Toledo& toledo() {
  static const Toledo data = [] {
    Toledo t;
    t.blow = dm::condition(dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/data/toledo_slow_rise.csv"));
    dm::MatchRequest request;
    request.elements = 10;
    t.automatic = dm::matchBlow(t.blow, request).solution.soil;
    return t;
  }();
  return data;
}

std::unique_ptr<ResistanceEditor> makeEditor() {
  auto editor = std::make_unique<ResistanceEditor>();
  editor->setBlow(toledo().blow, toledo().automatic, toledo().blow.precompression_N);
  editor->resize(1600, 1000);
  editor->show();
  QApplication::processEvents();
  return editor;
}

bool identical(const dm::SoilParameters& a, const dm::SoilParameters& b) {
  return a.ultimate_N == b.ultimate_N && a.quake_m == b.quake_m && a.damping_Nspm == b.damping_Nspm;
}

void expectSameQuality(const dm::MatchQuality& a, const dm::MatchQuality& b) {
  EXPECT_EQ(a.quality, b.quality);
  EXPECT_EQ(a.e1, b.e1);
  EXPECT_EQ(a.e2, b.e2);
  EXPECT_EQ(a.e3, b.e3);
}

void sendMouse(QWidget* w, QEvent::Type type, const QPointF& pos, Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &e);
}

//! Drags element e's S0 bar end from its current end to canvas x = \p toX.
void dragBar(dm::ResistanceBarChart* chart, int e, double toX) {
  const QRectF bar = chart->ultimateBarRect(e);
  const QPointF start(bar.right() - 1.0, bar.center().y());
  sendMouse(chart->canvas(), QEvent::MouseButtonPress, start, Qt::LeftButton);
  sendMouse(chart->canvas(), QEvent::MouseMove, QPointF(0.5 * (start.x() + toX), start.y()), Qt::LeftButton);
  sendMouse(chart->canvas(), QEvent::MouseMove, QPointF(toX, start.y()), Qt::LeftButton);
  sendMouse(chart->canvas(), QEvent::MouseButtonRelease, QPointF(toX, start.y()), Qt::NoButton);
}

TEST(ResistanceEditor, EditingS0ChangesForceAndQualityAndUndoRestoresThemExactly) {
  auto editor = makeEditor();
  int edits = 0;
  QObject::connect(editor.get(), &ResistanceEditor::solutionEdited, [&] { ++edits; });
  const dm::SoilParameters soil0 = editor->soil();
  const Eigen::VectorXd force0 = editor->computedForce();
  const dm::MatchQuality q0 = editor->quality();
  const double capacity0 = editor->capacity();
  ASSERT_GT(soil0.ultimate_N(kEdited), 35e3);

  // Through the table, in kN as shown: S0 - 35 kN.
  ResistanceTableModel* model = editor->tableModel();
  const QModelIndex cell = model->index(kEdited, ResistanceTableModel::UltimateColumn);
  const double shown = model->data(cell, Qt::EditRole).toDouble();
  EXPECT_EQ(shown, soil0.ultimate_N(kEdited) / 1e3);
  ASSERT_TRUE(model->setData(cell, shown - 35.0, Qt::EditRole));
  EXPECT_EQ(edits, 1);
  EXPECT_EQ(editor->session()->undoStack()->count(), 1);
  EXPECT_EQ(editor->soil().ultimate_N(kEdited), (shown - 35.0) * 1e3);
  EXPECT_NEAR(editor->capacity(), capacity0 - 35e3, 1e-6);
  const Eigen::VectorXd force1 = editor->computedForce();
  const dm::MatchQuality q1 = editor->quality();
  ASSERT_EQ(force1.size(), force0.size());
  EXPECT_GT((force1 - force0).cwiseAbs().maxCoeff(), 5e3);  // 35 kN less toe resistance shows at the top
  EXPECT_NE(q1.quality, q0.quality);
  EXPECT_NE(q1.e3, q0.e3);
  // The result panel follows immediately.
  const auto* capacityLabel = editor->findChild<QLabel*>(QStringLiteral("capacityValue"));
  ASSERT_NE(capacityLabel, nullptr);
  EXPECT_TRUE(capacityLabel->text().contains(QString::number(editor->capacity() / 1e3, 'f', 1)));

  editor->undoAction()->trigger();
  EXPECT_EQ(edits, 2);
  EXPECT_TRUE(identical(editor->soil(), soil0));
  ASSERT_EQ(editor->computedForce().size(), force0.size());
  for (Eigen::Index k = 0; k < force0.size(); ++k) EXPECT_EQ(editor->computedForce()(k), force0(k)) << k;
  expectSameQuality(editor->quality(), q0);
  EXPECT_EQ(editor->capacity(), capacity0);

  editor->redoAction()->trigger();
  EXPECT_EQ(editor->soil().ultimate_N(kEdited), (shown - 35.0) * 1e3);
  EXPECT_TRUE(editor->computedForce() == force1);
  expectSameQuality(editor->quality(), q1);
}

TEST(ResistanceEditor, ConsecutiveNudgesOfOneCellAreOneUndoStep) {
  auto editor = makeEditor();
  QTableView* table = editor->tableView();
  const dm::SoilParameters soil0 = editor->soil();
  QUndoStack* stack = editor->session()->undoStack();
  const int e = 5;
  table->setFocus();
  table->setCurrentIndex(editor->tableModel()->index(e, ResistanceTableModel::UltimateColumn));
  auto key = [&](int k, Qt::KeyboardModifiers mods) {
    QKeyEvent press(QEvent::KeyPress, k, mods);
    QCoreApplication::sendEvent(table, &press);
  };
  key(Qt::Key_Plus, Qt::NoModifier);
  key(Qt::Key_Plus, Qt::NoModifier);
  key(Qt::Key_Minus, Qt::ControlModifier);
  EXPECT_EQ(stack->count(), 1);
  EXPECT_EQ(editor->soil().ultimate_N(e), soil0.ultimate_N(e) * 1.05 * 1.05 * 0.99);

  // Another cell starts a new step; so does the first cell again after it.
  table->setCurrentIndex(editor->tableModel()->index(e, ResistanceTableModel::DampingColumn));
  key(Qt::Key_Minus, Qt::NoModifier);
  EXPECT_EQ(stack->count(), 2);
  EXPECT_EQ(editor->soil().damping_Nspm(e), soil0.damping_Nspm(e) * 0.95);

  stack->undo();
  stack->undo();
  EXPECT_TRUE(identical(editor->soil(), soil0));
}

// Issue #20, item 12: a click on the cell that is already current opened an editor, and "+" then typed a
// plus sign instead of nudging.
TEST(ResistanceEditor, AClickOnTheCurrentCellDoesNotOpenAnEditorSoPlusStillNudges) {
  auto editor = makeEditor();
  QTableView* table = editor->tableView();
  const dm::SoilParameters soil0 = editor->soil();
  const int e = 4;
  const QModelIndex cell = editor->tableModel()->index(e, ResistanceTableModel::UltimateColumn);
  table->setFocus();
  table->setCurrentIndex(cell);
  const QPointF at = table->visualRect(cell).center();
  for (int click = 0; click < 2; ++click) {
    sendMouse(table->viewport(), QEvent::MouseButtonPress, at, Qt::LeftButton);
    sendMouse(table->viewport(), QEvent::MouseButtonRelease, at, Qt::NoButton);
  }
  // SelectedClicked would open the editor after the double-click interval.
  QElapsedTimer wait;
  wait.start();
  while (wait.elapsed() < QApplication::doubleClickInterval() + 300) QCoreApplication::processEvents();
  int editors = 0;  // an open cell editor is a visible line edit or spin box over the viewport
  for (QWidget* w : table->viewport()->findChildren<QWidget*>())
    if (w->isVisible() && (qobject_cast<QLineEdit*>(w) || qobject_cast<QAbstractSpinBox*>(w))) ++editors;
  EXPECT_EQ(editors, 0) << "no editor opened by a click";
  QKeyEvent plus(QEvent::KeyPress, Qt::Key_Plus, Qt::NoModifier, QStringLiteral("+"));
  QCoreApplication::sendEvent(table, &plus);
  EXPECT_EQ(editor->soil().ultimate_N(e), soil0.ultimate_N(e) * 1.05) << "+ nudged the current cell by 5 %";
}

TEST(ResistanceEditor, LockedElementIgnoresBarDragsAndMoves) {
  auto editor = makeEditor();
  dm::ResistanceBarChart* chart = editor->barChart();
  ResistanceTableModel* model = editor->tableModel();
  QUndoStack* stack = editor->session()->undoStack();
  const int e = 5;
  const dm::SoilParameters soil0 = editor->soil();
  ASSERT_TRUE(chart->ultimateBarRect(e).isValid());

  ASSERT_TRUE(model->setData(model->index(e, ResistanceTableModel::LockColumn), Qt::Checked, Qt::CheckStateRole));
  EXPECT_TRUE(editor->session()->isLocked(e));
  int requests = 0;
  QObject::connect(chart, &dm::ResistanceBarChart::ultimateEditRequested, [&] { ++requests; });
  dragBar(chart, e, chart->ultimateBarRect(e).right() + 120.0);
  EXPECT_EQ(requests, 0);
  EXPECT_FALSE(editor->moveShear(e, e + 1, 1e3));
  EXPECT_FALSE(editor->moveShear(kEdited, e, 1e3));
  EXPECT_TRUE(identical(editor->soil(), soil0));
  EXPECT_EQ(stack->count(), 0);

  // Unlocked, the same drag sets S0 to the force under the cursor, as one undo step.
  ASSERT_TRUE(model->setData(model->index(e, ResistanceTableModel::LockColumn), Qt::Unchecked, Qt::CheckStateRole));
  const double toX = chart->ultimateBarRect(e).right() + 120.0;
  const double expected_N = chart->canvasMap(QwtPlot::xBottom).invTransform(toX) * 1e3;
  dragBar(chart, e, toX);
  EXPECT_EQ(requests, 1);
  EXPECT_EQ(stack->count(), 1);
  EXPECT_NEAR(editor->soil().ultimate_N(e), expected_N, 1e-9 * expected_N);
  EXPECT_GT(editor->soil().ultimate_N(e), soil0.ultimate_N(e));
  stack->undo();
  EXPECT_TRUE(identical(editor->soil(), soil0));
}

TEST(ResistanceEditor, UsUnitsConvertHeadersValuesAndEditsByTheExactFactors) {
  auto editor = makeEditor();
  ResistanceTableModel* model = editor->tableModel();
  auto header = [&](int c) { return model->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString(); };
  auto value = [&](int r, int c) { return model->data(model->index(r, c), Qt::EditRole).toDouble(); };
  EXPECT_EQ(header(ResistanceTableModel::UltimateColumn), QStringLiteral("S\u2080\n(kN)"));
  const int e = 3;
  const double s0kN = value(e, ResistanceTableModel::UltimateColumn);
  const double quakeMm = value(e, ResistanceTableModel::QuakeColumn);
  const double dampingSI = value(e, ResistanceTableModel::DampingColumn);
  const double depthM = value(e, ResistanceTableModel::DepthColumn);

  editor->setUnitSystem(dm::units::System::US);
  EXPECT_EQ(header(ResistanceTableModel::DepthColumn), QStringLiteral("Depth\n(ft)"));
  EXPECT_EQ(header(ResistanceTableModel::UltimateColumn), QStringLiteral("S\u2080\n(kip)"));
  EXPECT_EQ(header(ResistanceTableModel::QuakeColumn), QStringLiteral("Quake\n(in)"));
  EXPECT_EQ(header(ResistanceTableModel::DampingColumn), QStringLiteral("Damping d\n(kip\u00B7s/ft)"));
  EXPECT_DOUBLE_EQ(s0kN / value(e, ResistanceTableModel::UltimateColumn), 4.4482216152605);
  EXPECT_DOUBLE_EQ(quakeMm / value(e, ResistanceTableModel::QuakeColumn), 25.4);
  EXPECT_DOUBLE_EQ(depthM / value(e, ResistanceTableModel::DepthColumn), 0.3048);
  EXPECT_DOUBLE_EQ(dampingSI / value(e, ResistanceTableModel::DampingColumn), 4448.2216152605 / 0.3048 / 1e3);
  EXPECT_TRUE(editor->barChart()->axisTitle(QwtPlot::xBottom).text().contains(QStringLiteral("kip")));
  EXPECT_TRUE(editor->findChild<QLabel*>(QStringLiteral("capacityValue"))->text().contains(QStringLiteral("kip")));

  // Typing in US units stores SI.
  ASSERT_TRUE(model->setData(model->index(e, ResistanceTableModel::UltimateColumn), 10.0));
  EXPECT_EQ(editor->soil().ultimate_N(e), 10.0 * dm::units::kip);
  ASSERT_TRUE(model->setData(model->index(e, ResistanceTableModel::QuakeColumn), 0.1));
  EXPECT_EQ(editor->soil().quake_m(e), 0.1 * dm::units::inch);

  // Damping as Smith J (s/ft) and as d c/EA.
  const double d = editor->soil().damping_Nspm(e);
  const double s0 = editor->soil().ultimate_N(e);
  editor->setDampingDisplay(dm::DampingDisplay::SmithJ);
  EXPECT_EQ(header(ResistanceTableModel::DampingColumn), QStringLiteral("Smith J\n(s/ft)"));
  EXPECT_DOUBLE_EQ(value(e, ResistanceTableModel::DampingColumn), d / s0 * 0.3048);
  ASSERT_TRUE(model->setData(model->index(e, ResistanceTableModel::DampingColumn), 0.05));
  EXPECT_DOUBLE_EQ(editor->soil().damping_Nspm(e), 0.05 / 0.3048 * s0);
  editor->setDampingDisplay(dm::DampingDisplay::Dimensionless);
  EXPECT_EQ(header(ResistanceTableModel::DampingColumn), QStringLiteral("d\u00B7c/EA\n(\u2013)"));
  const double z = toledo().blow.impedance_Nspm;
  EXPECT_DOUBLE_EQ(value(e, ResistanceTableModel::DampingColumn), editor->soil().damping_Nspm(e) / z);
  ASSERT_TRUE(model->setData(model->index(e, ResistanceTableModel::DampingColumn), 0.2));
  EXPECT_EQ(editor->soil().damping_Nspm(e), 0.2 * z);
  // J is undefined without S0: the cell is empty and not editable.
  editor->setDampingDisplay(dm::DampingDisplay::SmithJ);
  ASSERT_EQ(editor->soil().ultimate_N(0), 0.0);
  EXPECT_FALSE(model->flags(model->index(0, ResistanceTableModel::DampingColumn)).testFlag(Qt::ItemIsEditable));
}

TEST(ResistanceEditor, MoveShearKeepsTheTotalAndIsOneUndoStep) {
  auto editor = makeEditor();
  const dm::SoilParameters soil0 = editor->soil();
  const dm::MatchQuality q0 = editor->quality();
  QUndoStack* stack = editor->session()->undoStack();
  // Data set 12: resistance taken from the bottom and given to the element above.
  ASSERT_TRUE(editor->moveShear(kEdited, 7, 10e3));
  EXPECT_EQ(stack->count(), 1);
  EXPECT_NEAR(editor->soil().totalUltimate(), soil0.totalUltimate(), 1e-9 * soil0.totalUltimate());
  EXPECT_EQ(editor->soil().ultimate_N(kEdited), soil0.ultimate_N(kEdited) - 10e3);
  EXPECT_EQ(editor->soil().ultimate_N(7), soil0.ultimate_N(7) + 10e3);
  EXPECT_NE(editor->quality().quality, q0.quality);
  // Into an element without resistance (quake 0 in the automatic solution): it gets a quake.
  ASSERT_EQ(soil0.ultimate_N(0), 0.0);
  ASSERT_TRUE(editor->moveShear(1, 0, 5e3));
  EXPECT_GT(editor->soil().quake_m(0), 0.0);
  EXPECT_FALSE(editor->moveShear(2, 3, soil0.ultimate_N(2) * 2.0));  // more than it has
  EXPECT_EQ(stack->count(), 2);
  stack->undo();
  stack->undo();
  EXPECT_TRUE(identical(editor->soil(), soil0));
  expectSameQuality(editor->quality(), q0);
}

TEST(ResistanceEditor, RendersAt1600x1000) {
  auto editor = makeEditor();
  editor->selectElement(kEdited);
  const QImage image = editor->grab().toImage();
  EXPECT_EQ(image.size(), QSize(1600, 1000));
  if (const char* path = std::getenv("DM_EDITOR_SCREENSHOT")) {
    EXPECT_TRUE(image.save(QString::fromLocal8Bit(path)));
  }
  editor->setUnitSystem(dm::units::System::US);
  if (const char* path = std::getenv("DM_EDITOR_SCREENSHOT_US")) {
    EXPECT_TRUE(editor->grab().toImage().save(QString::fromLocal8Bit(path)));
  }
}

}  // namespace
