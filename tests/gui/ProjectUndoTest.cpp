// Issue #17: one project-wide history. Every edit of the workstation is made the way the user makes it
// (a marker drag, a panel switch, the solutions panel, the editor's table and effects, an import, the
// View and Analysis menus), then the whole walk is taken back with Ctrl+Z, one step at a time, and each
// step must give back exactly the project (as it would be saved) and the view state it had before that
// edit. Ctrl+Shift+Z then replays it to the end.

#include <string>
#include <vector>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QKeySequence>
#include <QTest>
#include <QUndoStack>

#include "AnalysisController.h"
#include "GuiFixture.h"
#include "InspectionController.h"
#include "ProjectController.h"
#include "ProjectDocument.h"
#include "TraceController.h"
#include "project/ProjectFile.h"
#include "record/CsvImportSpecJson.h"
#include "widgets/ImportBatch.h"
#include "widgets/InspectionSession.h"
#include "widgets/MarkerPanel.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/ResistanceTableModel.h"
#include "widgets/SolutionListModel.h"
#include "widgets/SolutionsPanel.h"
#include "widgets/TraceView.h"

namespace {

using dm::test::slurp;

class ProjectUndo : public dm::test::GuiFixture {
 protected:
  //! The project as it would be saved, plus what the document keeps beside it (t_m, effects, the
  //! blow shown): two equal states are the same to the user.
  std::string state() {
    const QString path = dir("state.dmproj");
    dm::ProjectFile::write(m_window->projects()->project(), path.toStdString(), false);
    const dm::ProjectDocument* doc = m_window->document();
    std::string s = slurp(path.toStdString());
    s += "\nshown " + std::to_string(doc->currentBlow());
    s += "\nt_m " + std::to_string(m_window->blow().tMaxVelocity_s);
    for (const auto& sol :
         m_window->projects()->project().blows[static_cast<std::size_t>(doc->currentBlow())].solutions)
      s += "\neffects of " + sol.name + ": " + doc->effects(doc->currentBlow(), sol.name).describe();
    return s;
  }
  void press(const QKeySequence& keys) {
    QTest::keySequence(m_window.get(), keys);
    QCoreApplication::processEvents();
  }
  dm::SolutionListModel* solutions() const { return m_window->solutions()->panel()->model(); }
  dm::ResistanceEditor* editor() const { return m_window->inspection()->editor(); }
};

TEST_F(ProjectUndo, CtrlZWalksBackEveryKindOfEditAndCtrlShiftZReplaysThem) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/f60_mixed.csv"), &error)) << error.toStdString();
  m_window->show();
  QApplication::setActiveWindow(m_window.get());
  ASSERT_TRUE(QTest::qWaitForWindowActive(m_window.get()));
  EXPECT_FALSE(m_window->projects()->modified());

  std::vector<std::string> before;  // the state before each edit
  std::vector<std::string> names;
  auto edit = [&](const char* name, const std::function<void()>& doIt) {
    before.push_back(state());
    names.emplace_back(name);
    const int steps = m_window->document()->undoStack()->index();
    doIt();
    QCoreApplication::processEvents();
    EXPECT_EQ(m_window->document()->undoStack()->index(), steps + 1) << name << " is one undo step";
    EXPECT_NE(state(), before.back()) << name << " changed nothing";
    EXPECT_TRUE(m_window->projects()->modified()) << name;
  };

  edit("a thesis-routine match (its solution)", [&] { ASSERT_EQ(match(QStringLiteral("thesis")), 0); });
  dm::TraceView* trace = m_window->traceView();
  edit("impact marker drag", [&] { Q_EMIT trace->impactMoved(0.05e-3); });
  edit("S_p marker drag", [&] { Q_EMIT trace->precompressionMoved(0.9 * m_window->blow().precompression_N); });
  edit("t_m marker drag", [&] { Q_EMIT trace->tMaxVelocityMoved(m_window->blow().tMaxVelocity_s + 0.1e-3); });
  edit("channel switch", [&] { m_window->traces()->panel()->averageBox("F2")->setChecked(false); });
  // The markers moved, so the solution is shown again on the new signals; it stays the current one.
  ASSERT_EQ(m_window->solutions()->panel()->currentRow(), 0);
  edit("duplicate solution", [&] { ASSERT_EQ(solutions()->duplicate(0), 1); });
  edit("rename solution", [&] { ASSERT_TRUE(solutions()->rename(1, QStringLiteral("second look"))); });
  edit("mark preferred", [&] { ASSERT_TRUE(solutions()->setPreferred(1)); });
  edit("delete solution", [&] { ASSERT_TRUE(solutions()->remove(1)); });
  m_window->solutions()->panel()->setCurrentRow(0);
  QCoreApplication::processEvents();
  ASSERT_TRUE(editor()->isEnabled());
  edit("resistance edit in the table (makes a 'by inspection' copy)", [&] {
    dm::ResistanceTableModel* table = editor()->tableModel();
    const QModelIndex cell = table->index(5, dm::ResistanceTableModel::UltimateColumn);
    ASSERT_TRUE(table->setData(cell, table->data(cell, Qt::EditRole).toDouble() + 20.0, Qt::EditRole));
  });
  edit("model effect ticked", [&] {
    auto* box = editor()->findChild<QCheckBox*>(QStringLiteral("effect_signal_lag"));
    ASSERT_NE(box, nullptr);
    box->setChecked(true);
  });
  edit("embedment", [&] { m_window->analysis()->setEmbedment(8.0); });
  edit("pile model", [&] { m_window->analysis()->setPileModel(dm::PileModelKind::Lumped); });
  edit("units", [&] { m_window->setUnitSystem(dm::units::System::US); });
  edit("field load test", [&] {
    ASSERT_TRUE(m_window->analysis()->loadLoadTest(source("data/loadtests/f60_field.csv"), &error))
        << error.toStdString();
  });
  edit("import of two blows", [&] {
    const dm::CsvImportSpec spec = dm::readImportSpec(dm::test::sourcePath("tests/data/import/time_2f_2a.json"));
    const auto blows =
        dm::importAll({source("tests/data/import/blow_a.csv"), source("tests/data/import/blow_b.csv")}, spec, &error);
    ASSERT_EQ(blows.size(), 2U) << error.toStdString();
    ASSERT_TRUE(m_window->projects()->importBlows(blows, &error)) << error.toStdString();
  });
  ASSERT_FALSE(HasFatalFailure());
  const std::string last = state();
  ASSERT_EQ(m_window->projects()->project().blows.size(), 3U);

  for (std::size_t k = before.size(); k-- > 0;) {
    press(QKeySequence::Undo);
    EXPECT_EQ(state(), before[k]) << "Ctrl+Z after " << names[k];
  }
  EXPECT_FALSE(m_window->projects()->modified()) << "all undone: the project is as opened";
  EXPECT_TRUE(m_window->projects()->project().blows[0].solutions.empty());
  EXPECT_EQ(m_window->projects()->project().blows.size(), 1U);

  for (std::size_t k = 1; k < before.size(); ++k) {
    press(QKeySequence::Redo);
    EXPECT_EQ(state(), before[k]) << "Ctrl+Shift+Z replays " << names[k - 1];
  }
  press(QKeySequence::Redo);
  EXPECT_EQ(state(), last) << "Ctrl+Shift+Z replays " << names.back();
  EXPECT_TRUE(m_window->projects()->modified());
}

TEST_F(ProjectUndo, SavingMarksTheCleanStateAndNavigatingIsNoEdit) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/twins/twins.dmproj"), &error)) << error.toStdString();
  QUndoStack* undo = m_window->document()->undoStack();
  ASSERT_TRUE(m_window->document()->setCurrentBlow(1, &error)) << error.toStdString();
  EXPECT_EQ(undo->count(), 0) << "showing another blow is no edit";
  EXPECT_FALSE(m_window->projects()->modified());
  m_window->setUnitSystem(m_window->unitSystem() == dm::units::System::SI ? dm::units::System::US
                                                                          : dm::units::System::SI);
  EXPECT_TRUE(m_window->projects()->modified());
  ASSERT_TRUE(m_window->projects()->saveProject(dir("saved.dmproj"), &error)) << error.toStdString();
  EXPECT_FALSE(m_window->projects()->modified());
  undo->undo();
  EXPECT_TRUE(m_window->projects()->modified()) << "undone past the save: unsaved again";
  undo->redo();
  EXPECT_FALSE(m_window->projects()->modified()) << "back at the saved state";
}

}  // namespace
