// Issue #20, items 1 and 2: unsaved work is not lost without a word (the title marks it, quitting and
// opening another file ask), and a field load test does not stay attached to the next pile.

#include <functional>

#include <QAbstractButton>
#include <QApplication>
#include <QFileInfo>
#include <QMessageBox>
#include <QTimer>
#include <QUndoStack>

#include "AnalysisController.h"
#include "GuiFixture.h"
#include "ProjectController.h"
#include "ProjectDocument.h"
#include "project/ProjectFile.h"
#include "record/RecordReader.h"

namespace {

class SavePrompt : public dm::test::GuiFixture {
 protected:
  void editSomething() {
    m_window->setUnitSystem(m_window->unitSystem() == dm::units::System::SI ? dm::units::System::US
                                                                            : dm::units::System::SI);
  }
};

TEST_F(SavePrompt, TheTitleMarksUnsavedEditsAndUndoingBackToTheSavedStateClearsIt) {
  ASSERT_TRUE(openToledo());
  const QString title = m_window->windowTitle();
  EXPECT_FALSE(title.endsWith(QLatin1Char('*'))) << title.toStdString();
  editSomething();
  EXPECT_EQ(m_window->windowTitle(), title + QLatin1Char('*'));
  m_window->document()->undoStack()->undo();
  EXPECT_EQ(m_window->windowTitle(), title) << "back at the state as opened";
}

TEST_F(SavePrompt, QuitWithUnsavedEditsAsksAndCancelKeepsTheWindowOpen) {
  ASSERT_TRUE(openToledo());
  m_window->show();
  QString asked;
  ASSERT_TRUE(m_window->close()) << "nothing unsaved: it closes without asking";
  m_window->show();
  editSomething();
  answer(QMessageBox::Cancel, &asked);
  EXPECT_FALSE(m_window->close()) << "Cancel keeps the window";
  EXPECT_TRUE(asked.contains(QStringLiteral("Save the changes"))) << asked.toStdString();
  EXPECT_TRUE(m_window->isVisible());
  EXPECT_TRUE(m_window->projects()->modified()) << "the edit is still there";

  answer(QMessageBox::Discard, &asked);
  EXPECT_TRUE(m_window->close()) << "Discard closes";
  EXPECT_FALSE(asked.isEmpty());
  EXPECT_FALSE(QFileInfo::exists(m_window->projects()->recoveryPath()))
      << "discarded on purpose: no recovery offered next time";
}

TEST_F(SavePrompt, SaveInThePromptWritesTheProjectBeforeQuitting) {
  ASSERT_TRUE(openToledo());
  const QString path = dir("toledo.dmproj");
  QString error;
  ASSERT_TRUE(m_window->projects()->saveProject(path, &error)) << error.toStdString();
  m_window->show();
  m_window->setUnitSystem(dm::units::System::US);
  EXPECT_EQ(dm::ProjectFile::read(path.toStdString()).units, dm::units::System::SI) << "not saved yet";
  QString asked;
  answer(QMessageBox::Save, &asked);
  EXPECT_TRUE(m_window->close());
  EXPECT_TRUE(asked.contains(QStringLiteral("toledo.dmproj"))) << asked.toStdString();
  EXPECT_EQ(dm::ProjectFile::read(path.toStdString()).units, dm::units::System::US) << "saved by the prompt";
  EXPECT_FALSE(m_window->projects()->modified());
}

TEST_F(SavePrompt, OpeningAnotherRecordAsksAndCancelKeepsTheEditedProject) {
  ASSERT_TRUE(openToledo());
  m_window->show();
  editSomething();
  QString asked;
  answer(QMessageBox::Cancel, &asked);
  m_window->openRecord(source("data/f60_mixed.csv"));
  EXPECT_FALSE(asked.isEmpty()) << "Open asked first";
  EXPECT_EQ(m_window->record().name,
            dm::RecordReader().readFile(dm::test::sourcePath("data/toledo_slow_rise.csv")).name)
      << "Cancel: still the edited record";
  EXPECT_TRUE(m_window->projects()->modified());
}

TEST_F(SavePrompt, AFieldLoadTestDoesNotStayAttachedToTheNextPile) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/f60_mixed.csv"), &error)) << error.toStdString();
  ASSERT_TRUE(m_window->analysis()->loadLoadTest(source("data/loadtests/f60_field.csv"), &error))
      << error.toStdString();
  ASSERT_TRUE(m_window->document()->loadTest().has_value());
  EXPECT_FALSE(m_window->analysis()->loadTestPath().isEmpty());
  // Another pile (an H-pile): the F-60 test is not its test.
  ASSERT_TRUE(m_window->openFile(source("data/hpile30_friction.csv"), &error)) << error.toStdString();
  EXPECT_FALSE(m_window->document()->loadTest().has_value());
  EXPECT_TRUE(m_window->analysis()->loadTestPath().isEmpty());
  EXPECT_FALSE(m_window->document()->project().loadTestPath.has_value()) << "nor saved with it";
}

}  // namespace
