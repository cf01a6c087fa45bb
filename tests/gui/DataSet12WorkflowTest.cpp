// The thesis data set 12 way of working (issue #4 §6), scripted on the bundled slow-rise record: run the
// automatic match, duplicate its solution to "by inspection", move resistance between two elements with
// the resistance editor, and check that both solutions are listed with their capacities (as the engine
// computes them; moving S0 keeps S_o, so they are equal) and that the overlay shows both computed forces.
// Also the golden images of the main window after that automatic match and of the resistance editor.

#include <QAction>
#include <QFontMetrics>
#include <QHeaderView>
#include <QImage>
#include <QPixmap>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>

#include "../widgets/ImageCompare.h"
#include "GuiFixture.h"
#include "InspectionController.h"
#include "ProjectController.h"
#include "match/InspectionModel.h"
#include "match/SolutionSignals.h"
#include "widgets/MatchView.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/SolutionListModel.h"
#include "widgets/SolutionsPanel.h"
#include "widgets/TraceView.h"

namespace {

using dm::test::curveY;

class DataSet12 : public dm::test::GuiFixture {};

TEST_F(DataSet12, AutomaticThenByInspectionKeepsBothWithCapacitiesAndOverlay) {
  ASSERT_TRUE(openToledo());
  ASSERT_EQ(match(QStringLiteral("auto")), 0);
  dm::SolutionsPanel* panel = m_window->solutions()->panel();
  const int copy = panel->model()->duplicate(0);
  ASSERT_EQ(copy, 1);
  panel->setCurrentRow(copy);
  dm::ResistanceEditor* editor = m_window->inspection()->editor();
  // Move 20 kN from the toe (0-based 9) to thesis element 9 (0-based 8), one undo step.
  ASSERT_TRUE(editor->moveShear(9, 8, 20e3));
  ASSERT_EQ(panel->solutions().size(), 2U) << "an inspection solution is edited in place";
  const dm::ProjectSolution automatic = panel->solutions()[0];
  const dm::ProjectSolution inspected = panel->solutions()[1];
  EXPECT_EQ(automatic.name, "automatic");
  EXPECT_EQ(inspected.name, "by inspection 1");
  EXPECT_NEAR(inspected.soil.ultimate_N(9), automatic.soil.ultimate_N(9) - 20e3, 1e-6);
  EXPECT_NEAR(inspected.soil.ultimate_N(8), automatic.soil.ultimate_N(8) + 20e3, 1e-6);

  // Both listed with the capacity the engine gives each soil (R_o = S_o + S_p, A3.7).
  const dm::BlowSignals& blow = m_window->blow();
  const double rAuto = dm::InspectionModel(blow, automatic.soil, automatic.precompression_N).capacity();
  const double rInsp = dm::InspectionModel(blow, inspected.soil, inspected.precompression_N).capacity();
  EXPECT_NEAR(rAuto, rInsp, 1e-9 * rAuto) << "moving S0 keeps S_o";
  const dm::SolutionListModel* model = panel->model();
  ASSERT_EQ(model->rowCount(), 2);
  const auto listed = [&](int row) {
    return model->data(model->index(row, dm::SolutionListModel::Capacity), Qt::UserRole).toDouble();
  };
  EXPECT_NEAR(listed(0), rAuto / 1e3, 1e-9);
  EXPECT_NEAR(listed(1), rInsp / 1e3, 1e-9);
  const dm::Project& project = m_window->projects()->project();
  ASSERT_EQ(project.blows[0].solutions.size(), 2U);
  EXPECT_EQ(project.blows[0].solutions[1].soil.ultimate_N, inspected.soil.ultimate_N);

  // Compare both: the match view draws the shown solution and the other one over it.
  panel->model()->setCompared(0, true);
  panel->model()->setCompared(1, true);
  dm::MatchView* view = m_window->inspection()->matchView();
  EXPECT_EQ(view->overlayName(), QStringLiteral("automatic"));
  const std::vector<double> computed = curveY(view->forcePlot(), QStringLiteral("computed"));
  const std::vector<double> overlay = curveY(view->forcePlot(), QStringLiteral("overlay"));
  dm::ForwardModelParams fp;
  fp.elements = 10;
  const Eigen::VectorXd fInsp = dm::simulateSolution(blow, inspected, fp).computedForce_N;
  const Eigen::VectorXd fAuto = dm::simulateSolution(blow, automatic, fp).computedForce_N;
  ASSERT_EQ(computed.size(), static_cast<std::size_t>(fInsp.size()));
  ASSERT_EQ(overlay.size(), static_cast<std::size_t>(fAuto.size()));
  double differ = 0.0;
  for (std::size_t k = 0; k < computed.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    EXPECT_NEAR(computed[k], fInsp(i) / 1e3, 1e-9) << k;
    EXPECT_NEAR(overlay[k], fAuto(i) / 1e3, 1e-9) << k;
    differ = std::max(differ, std::abs(computed[k] - overlay[k]));
  }
  EXPECT_GT(differ, 0.5) << "the two solutions' forces differ (kN)";
}

//! The window (or one of its tabs) grabbed at 1600 x 1000 against a committed golden PNG: at most 0.5 % of
//! the pixels may differ by more than 40 per channel (anti-aliasing, font hinting), not more.
void expectGolden(QWidget& w, const char* name, const QString& diffDir) {
  const QImage image = w.grab().toImage();
  const auto r = dm::test::compareToGolden(image, dm::test::goldenPath(QString::fromLatin1(name)), diffDir);
  std::printf("golden %s: %s\n", name, qPrintable(r.message));
  EXPECT_TRUE(r.ok) << r.message.toStdString();
}

TEST_F(DataSet12, GoldenMainWindowAndResistanceEditorAfterTheAutomaticMatch) {
  ASSERT_TRUE(openToledo());
  m_window->show();
  ASSERT_EQ(match(QStringLiteral("auto")), 0);  // the optimizer's fixed seed: deterministic
  m_window->statusBar()->clearMessage();        // the run time is no part of the picture
  ASSERT_TRUE(m_window->raiseView(QStringLiteral("traces")));
  QCoreApplication::processEvents();
  ASSERT_EQ(m_window->size(), QSize(1600, 1000));
  expectGolden(*m_window, "gui_main_window.png", m_tmp.path());
  ASSERT_TRUE(m_window->raiseView(QStringLiteral("editor")));
  QCoreApplication::processEvents();
  expectGolden(*m_window->inspection()->editor(), "gui_resistance_editor.png", m_tmp.path());
}

// Issue #15: View -> Waves down and up is one toggle for the traces (WD, WU) and the match view (measured and
// computed WU of the solution shown).
TEST_F(DataSet12, TheWavesToggleShowsTheWavesInTheTracesAndTheMatchView) {
  ASSERT_TRUE(openToledo());
  m_window->show();
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  auto* waves = m_window->findChild<QAction*>(QStringLiteral("actionWaves"));
  ASSERT_NE(waves, nullptr);
  dm::MatchView* view = m_window->inspection()->matchView();
  ASSERT_NE(view->solutionSignals(), nullptr);
  EXPECT_EQ(view->forcePlot()->curve(QStringLiteral("WU_measured")), nullptr);
  waves->setChecked(true);
  EXPECT_TRUE(view->showWaves());
  EXPECT_TRUE(m_window->traceView()->showWaves());
  EXPECT_NE(m_window->traceView()->curve(QStringLiteral("WU")), nullptr);
  const dm::SolutionSignals& s = *view->solutionSignals();
  const std::vector<double> computed = curveY(view->forcePlot(), QStringLiteral("WU_computed"));
  ASSERT_EQ(computed.size(), static_cast<size_t>(s.t.size()));
  for (Eigen::Index k = 0; k < s.t.size(); k += 13)
    EXPECT_NEAR(computed[static_cast<size_t>(k)], 0.5 * (s.computedForce_N(k) - s.measuredZv_N(k)) / 1e3, 1e-9);
  EXPECT_EQ(curveY(view->forcePlot(), QStringLiteral("WU_measured")).size(), computed.size());
  ASSERT_TRUE(m_window->raiseView(QStringLiteral("match")));
  QCoreApplication::processEvents();
  waves->setChecked(false);
  QCoreApplication::processEvents();
  EXPECT_EQ(view->forcePlot()->curve(QStringLiteral("WU_measured")), nullptr);
  EXPECT_EQ(m_window->traceView()->curve(QStringLiteral("WU")), nullptr);
}

// Regression: the Solutions table cut the MQ column to "0..." at 1600 x 1000 once a run had finished (its
// columns were fitted to their contents before the results arrived).
TEST_F(DataSet12, SolutionsTableShowsEveryColumnInFullAfterTheAutomaticMatch) {
  ASSERT_TRUE(openToledo());
  m_window->show();
  ASSERT_EQ(match(QStringLiteral("auto")), 0);
  QCoreApplication::processEvents();
  dm::SolutionsPanel* panel = m_window->solutions()->panel();
  ASSERT_EQ(panel->model()->duplicate(0), 1);  // method "inspection", the widest method name
  QCoreApplication::processEvents();
  const QAbstractItemView* table = panel->findChild<QTableView*>();  // sizeHintForColumn is public here
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->model()->rowCount(), 2);
  const QHeaderView* header = panel->findChild<QTableView*>()->horizontalHeader();
  for (int c = 0; c < dm::SolutionListModel::ColumnCount; ++c) {
    // sizeHintForColumn: the widest row text with the cell's padding, as the delegate paints it.
    EXPECT_GE(header->sectionSize(c), table->sizeHintForColumn(c)) << "column " << c;
    EXPECT_GE(header->sectionSize(c), header->sectionSizeHint(c)) << "header of column " << c;
  }
  EXPECT_LE(header->length(), table->viewport()->width()) << "no column outside the view";
}

}  // namespace
