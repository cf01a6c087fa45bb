// Issue #20, "Deliver": project and blow notes and the site form in the Notes dock, each edit an undo step
// (a typing burst one step), saved and read back; the site data in the report's title block; and the
// project report: one PDF with one title block, a summary row per blow and each blow's pages, in the units
// of View -> Units.

#include <QAction>
#include <QDockWidget>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProcess>
#include <QTest>
#include <QUndoStack>

#include "AnalysisController.h"
#include "BlowController.h"
#include "GuiFixture.h"
#include "NotesController.h"
#include "ProjectController.h"
#include "ProjectDocument.h"
#include "ProjectReportController.h"
#include "project/ProjectFile.h"
#include "record/RecordReader.h"
#include "report/ProjectReportData.h"
#include "widgets/BlowNavigator.h"
#include "widgets/NotesPanel.h"
#include "widgets/SiteForm.h"

namespace {

QString pdfText(const QString& path) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), path, QStringLiteral("-")});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
  return QString::fromUtf8(p.readAllStandardOutput());
}

class NotesAndProjectReport : public dm::test::GuiFixture {
 protected:
  dm::NotesController* notes() const { return m_window->findChild<dm::NotesController*>(); }
  dm::ProjectReportController* reports() const { return m_window->findChild<dm::ProjectReportController*>(); }
  dm::SiteForm* form() const { return notes()->panel()->siteForm(); }
  //! Types \p text into the site form's field \p i, as the user does (textEdited per key).
  void typeField(int i, const char* text) {
    QTest::keyClicks(form()->field(i), QString::fromUtf8(text));
    QCoreApplication::processEvents();
  }
  //! Three blows (three records) with one solution each, 300, 400 and 500 kN of shear, and site data.
  QString threeBlowProject() {
    dm::Project p;
    p.name = "three blows";
    p.site.site = "Maumee river bridge";
    p.site.pile = "P-17";
    p.site.testDate = "2026-03-14";
    p.site.operatorName = "R. Tester";
    p.notes = "Restrike after seven days.";
    int k = 0;
    for (const char* rec : {"data/steel10_toe.csv", "data/toledo_slow_rise.csv", "data/f60_mixed.csv"}) {
      dm::ProjectBlow b;
      b.recordPath = dm::test::sourcePath(rec);
      b.record = dm::RecordReader().readFile(b.recordPath);
      dm::ProjectSolution s;
      s.name = "by inspection " + std::to_string(k + 1);
      s.method = "inspection";
      s.soil = dm::SoilParameters::zeros(10);
      for (int e = 1; e < 10; ++e) s.soil.ultimate_N(e) = (300e3 + 100e3 * k) / 9.0;
      s.soil.quake_m.setConstant(2.5e-3);
      s.soil.damping_Nspm.setConstant(20e3);
      s.preferred = true;
      s.hasResults = false;
      b.solutions.push_back(s);
      b.notes = "blow notes " + std::to_string(k + 1);
      p.blows.push_back(std::move(b));
      ++k;
    }
    const QString path = dir("three.dmproj");
    dm::ProjectFile::write(p, path.toStdString(), false);
    return path;
  }
};

TEST_F(NotesAndProjectReport, NotesAndSiteFormAreUndoableAndSavedWithTheProject) {
  ASSERT_TRUE(openToledo());
  ASSERT_NE(notes(), nullptr);
  EXPECT_TRUE(notes()->dock()->isHidden()) << "hidden by default, so the main window looks as before";
  dm::ProjectDocument* doc = m_window->document();
  QUndoStack* undo = doc->undoStack();
  const int start = undo->count();

  QTest::keyClicks(notes()->panel()->projectNotes(), QStringLiteral("Restrike, day 7"));
  QCoreApplication::processEvents();
  EXPECT_EQ(doc->project().notes, "Restrike, day 7");
  EXPECT_EQ(undo->count(), start + 1) << "a typing burst is one undo step";
  QTest::keyClicks(notes()->panel()->blowNotes(), QStringLiteral("cushion replaced"));
  QCoreApplication::processEvents();
  EXPECT_EQ(doc->current().notes, "cushion replaced");
  EXPECT_EQ(undo->count(), start + 2) << "the blow's notes are another step";
  typeField(0, "Maumee river bridge");
  typeField(1, "P-17");
  typeField(2, "2026-03-14");
  typeField(3, "R. Tester");
  EXPECT_EQ(undo->count(), start + 6) << "one step per field typed";
  EXPECT_EQ(doc->project().site.pile, "P-17");
  EXPECT_TRUE(doc->modified());

  // Ctrl+Z in a field is the window's Edit -> Undo, not the field's own history.
  for (QWidget* field : std::initializer_list<QWidget*>{form()->field(3), notes()->panel()->projectNotes()}) {
    QKeyEvent override(QEvent::ShortcutOverride, Qt::Key_Z, Qt::ControlModifier);
    QCoreApplication::sendEvent(field, &override);
    EXPECT_FALSE(override.isAccepted()) << "the field leaves Ctrl+Z to the window";
  }
  undo->undo();  // the operator
  EXPECT_TRUE(doc->project().site.operatorName.empty());
  EXPECT_TRUE(form()->field(3)->text().isEmpty()) << "the form shows the undone state";
  EXPECT_EQ(form()->field(1)->text(), QStringLiteral("P-17"));
  undo->redo();
  EXPECT_EQ(form()->field(3)->text(), QStringLiteral("R. Tester"));
  for (int i = 0; i < 6; ++i) undo->undo();
  EXPECT_TRUE(doc->project().notes.empty());
  EXPECT_TRUE(doc->current().notes.empty());
  EXPECT_TRUE(doc->project().site.empty());
  EXPECT_TRUE(notes()->panel()->projectNotes()->toPlainText().isEmpty());
  EXPECT_TRUE(notes()->panel()->blowNotes()->toPlainText().isEmpty());
  for (int i = 0; i < 6; ++i) undo->redo();
  EXPECT_EQ(notes()->panel()->projectNotes()->toPlainText(), QStringLiteral("Restrike, day 7"));
  EXPECT_EQ(notes()->panel()->blowNotes()->toPlainText(), QStringLiteral("cushion replaced"));

  const QString path = dir("notes.dmproj");
  QString error;
  ASSERT_TRUE(m_window->projects()->saveProject(path, &error)) << error.toStdString();
  EXPECT_FALSE(doc->modified());
  newWindow();
  ASSERT_TRUE(m_window->openFile(path, &error)) << error.toStdString();
  QCoreApplication::processEvents();
  EXPECT_EQ(notes()->panel()->projectNotes()->toPlainText(), QStringLiteral("Restrike, day 7"));
  EXPECT_EQ(notes()->panel()->blowNotes()->toPlainText(), QStringLiteral("cushion replaced"));
  const dm::SiteInfo site = form()->site();
  EXPECT_EQ(site.site, "Maumee river bridge");
  EXPECT_EQ(site.pile, "P-17");
  EXPECT_EQ(site.testDate, "2026-03-14");
  EXPECT_EQ(site.operatorName, "R. Tester");
  EXPECT_EQ(m_window->document()->project().site, site);
}

TEST_F(NotesAndProjectReport, TheSingleBlowReportsTitleBlockHasTheSiteData) {
  ASSERT_TRUE(openToledo());
  typeField(0, "Maumee river bridge");
  typeField(1, "P-17");
  typeField(2, "2026-03-14");
  typeField(3, "R. Tester");
  QTest::keyClicks(notes()->panel()->blowNotes(), QStringLiteral("cushion replaced"));
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  const QString path = dir("single.pdf");
  QString error;
  ASSERT_TRUE(m_window->analysis()->exportReport(path, &error)) << error.toStdString();
  const QString text = pdfText(path);
  ASSERT_FALSE(text.isEmpty()) << "pdftotext could not read " << path.toStdString();
  for (const char* s : {"Maumee river bridge", "P-17", "2026-03-14", "R. Tester", "cushion replaced"})
    EXPECT_TRUE(text.contains(QString::fromUtf8(s))) << s;
  EXPECT_TRUE(text.contains(QStringLiteral("operator")));
}

TEST_F(NotesAndProjectReport, TheProjectReportCoversEveryBlowInTheWindowsUnits) {
  const QString project = threeBlowProject();
  QString error;
  ASSERT_TRUE(m_window->openFile(project, &error)) << error.toStdString();
  QCoreApplication::processEvents();
  m_window->setUnitSystem(dm::units::System::US);
  ASSERT_NE(reports(), nullptr);
  EXPECT_TRUE(reports()->action()->isEnabled());
  const QString path = dir("project.pdf");
  ASSERT_TRUE(reports()->exportProjectReport(path, {}, &error)) << error.toStdString();
  const QString text = pdfText(path);
  ASSERT_FALSE(text.isEmpty()) << "pdftotext could not read " << path.toStdString();
  EXPECT_EQ(text.count(QStringLiteral("DeltaMatch project report")), 1) << "one title block";
  EXPECT_EQ(text.count(QStringLiteral("DeltaMatch report")), 0) << "no single-blow title blocks";
  for (const char* s : {"Maumee river bridge", "P-17", "2026-03-14", "R. Tester", "Restrike after seven days."})
    EXPECT_TRUE(text.contains(QString::fromUtf8(s))) << s;
  EXPECT_TRUE(text.contains(QStringLiteral("capacity R_o (kip)"))) << "the summary in View -> Units";
  EXPECT_FALSE(text.contains(QStringLiteral("kN "))) << "no SI force anywhere";
  EXPECT_TRUE(text.contains(QStringLiteral("Capacity by blow")));
  // Each blow: a summary row with its R_o in kip, its own pages under its heading, its notes.
  const dm::ProjectReportData expected =
      dm::prepareProjectReport(m_window->document()->project(), {}, std::nullopt, "2026-01-01");
  ASSERT_EQ(expected.blows.size(), 3U);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& d = expected.blows[k];
    const QString ro = QString::number(d.match.solution.capacity() / dm::units::kip, 'f', 1);
    EXPECT_TRUE(text.contains(ro)) << "R_o of blow " << k + 1 << ": " << ro.toStdString() << " kip";
    EXPECT_TRUE(text.contains(QStringLiteral("Blow %1").arg(QString::fromStdString(d.record.blow)))) << d.record.blow;
    EXPECT_TRUE(text.contains(QStringLiteral("by inspection %1").arg(k + 1)));
    EXPECT_TRUE(text.contains(QStringLiteral("blow notes %1").arg(k + 1)));
  }
  const int allPages = reports()->lastPageCount();
  EXPECT_GT(allPages, 3 * 3) << "each blow's text and figure pages";

  // The blows selected in the Blows dock: the first and the third.
  dm::BlowNavigator* navigator = m_window->blows()->navigator();
  navigator->selectBlows({0, 2});
  ASSERT_EQ(navigator->selectedBlows(), (std::vector<int>{0, 2}));
  const QString selected = dir("selected.pdf");
  ASSERT_TRUE(reports()->exportProjectReport(selected, navigator->selectedBlows(), &error)) << error.toStdString();
  const QString part = pdfText(selected);
  EXPECT_TRUE(part.contains(QStringLiteral("Blow S-1 ")) || part.contains(QStringLiteral("Blow S-1\n")));
  EXPECT_TRUE(part.contains(QStringLiteral("Blow S-26")));
  EXPECT_FALSE(part.contains(QStringLiteral("Blow S-12"))) << "the unselected blow is left out";
  EXPECT_LT(reports()->lastPageCount(), allPages);

  m_window->setUnitSystem(dm::units::System::SI);
  ASSERT_TRUE(reports()->exportProjectReport(selected, {}, &error)) << error.toStdString();
  EXPECT_TRUE(pdfText(selected).contains(QStringLiteral("capacity R_o (kN)")));
}

}  // namespace
