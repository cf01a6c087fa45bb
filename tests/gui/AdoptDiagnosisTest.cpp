// Issue #20, item 6: the doctor's result is not a dead end. Adopt as solution adds its refit with the chosen
// effects to the blow (one undo step), the Solutions dock shows the doctor's MQ, and the editor shows the
// solution with those effects ticked.

#include <QCheckBox>
#include <QDockWidget>
#include <QPushButton>
#include <QUndoStack>

#include "AnalysisController.h"
#include "GuiFixture.h"
#include "InspectionController.h"
#include "ProjectController.h"
#include "ProjectDocument.h"
#include "diagnose/Diagnosis.h"
#include "widgets/DiagnoseRunner.h"
#include "widgets/DoctorView.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/SolutionsPanel.h"

namespace {

class AdoptDiagnosis : public dm::test::GuiFixture {};

TEST_F(AdoptDiagnosis, AdoptingTheDoctorsRefitAddsItWithItsEffectsAndMQ) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/doctor/lag_steel18.csv"), &error)) << error.toStdString();
  dm::DoctorView* doctor = m_window->analysis()->doctor();
  EXPECT_FALSE(doctor->adoptButton()->isEnabled()) << "nothing to adopt before a diagnosis";
  bool shown = false;
  QObject::connect(doctor, &dm::DoctorView::diagnosisShown, [&] { shown = true; });
  ASSERT_TRUE(doctor->startDiagnosis());
  ASSERT_TRUE(dm::test::waitFor([&] { return shown; }, 300000)) << "the diagnosis did not finish";
  const auto d = doctor->diagnosis();
  ASSERT_NE(d, nullptr);
  ASSERT_TRUE(d->chosen.has(dm::EffectKind::SignalLag)) << d->chosen.describe();
  ASSERT_TRUE(doctor->adoptButton()->isEnabled());

  const int steps = m_window->document()->undoStack()->index();
  doctor->adoptButton()->click();
  QCoreApplication::processEvents();
  const auto& solutions = m_window->projects()->project().blows[0].solutions;
  ASSERT_EQ(solutions.size(), 1U);
  EXPECT_EQ(solutions[0].name, "doctor");
  EXPECT_EQ(solutions[0].method, "doctor");
  EXPECT_EQ(solutions[0].quality.quality, d->finalQuality()) << "the Solutions dock shows the doctor's MQ";
  EXPECT_EQ(solutions[0].soil.ultimate_N, d->final.soil.ultimate_N);
  EXPECT_EQ(m_window->document()->effects(0, "doctor").describe(), d->chosen.describe());
  EXPECT_EQ(m_window->document()->undoStack()->index(), steps + 1) << "one undo step";
  EXPECT_EQ(m_window->solutions()->panel()->currentRow(), 0) << "shown at once";
  auto* lag = m_window->inspection()->editor()->findChild<QCheckBox*>(QStringLiteral("effect_signal_lag"));
  ASSERT_NE(lag, nullptr);
  EXPECT_TRUE(lag->isChecked()) << "the editor analyses it with the doctor's effects";

  m_window->document()->undoStack()->undo();
  EXPECT_TRUE(m_window->projects()->project().blows[0].solutions.empty());
}

}  // namespace

namespace {

// Issue #20, item 7: showing the docked Diagnose view does not grow the window past the screen.
TEST_F(AdoptDiagnosis, TheDiagnoseDockDoesNotGrowTheWindow) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/f60_mixed.csv"), &error)) << error.toStdString();
  m_window->resize(1366, 768);
  m_window->show();
  QCoreApplication::processEvents();
  const QSize before = m_window->size();
  m_window->analysis()->doctorDock()->show();
  m_window->analysis()->doctorDock()->raise();
  for (int k = 0; k < 5; ++k) QCoreApplication::processEvents();
  EXPECT_LE(m_window->height(), before.height()) << "the window grew to " << m_window->height() << " px";
  EXPECT_LE(m_window->width(), before.width());
  m_window->analysis()->doctorDock()->hide();
  for (int k = 0; k < 5; ++k) QCoreApplication::processEvents();
  EXPECT_LE(m_window->height(), before.height());
}

}  // namespace

namespace {

// Issue #20, item 6: an effect ticked by hand on the shown solution stays in the model when Match auto runs
// again, and is fitted with the soil (the CLI's --effect ... --fit-effects); it used to be dropped.
TEST_F(AdoptDiagnosis, MatchAutoKeepsAndFitsTheEffectTickedOnTheShownSolution) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/doctor/lag_steel18.csv"), &error)) << error.toStdString();
  ASSERT_EQ(match(QStringLiteral("auto")), 0);
  auto* lag = m_window->inspection()->editor()->findChild<QCheckBox*>(QStringLiteral("effect_signal_lag"));
  ASSERT_NE(lag, nullptr);
  ASSERT_FALSE(lag->isChecked());
  lag->click();  // ticked by hand at its neutral start value
  QCoreApplication::processEvents();
  dm::ProjectDocument* doc = m_window->document();
  const std::string first = doc->currentSolution(0);
  ASSERT_TRUE(doc->effects(0, first).has(dm::EffectKind::SignalLag)) << "the tick is an edit of the solution";
  // The tick made a solution of its own ("by inspection"), analysed with the effect at its start value.
  const auto& solutions = m_window->projects()->project().blows[0].solutions;
  double before = -1.0;
  for (const auto& s : solutions)
    if (s.name == first) before = s.quality.quality;
  ASSERT_GT(before, 0.0) << first;

  const int row = match(QStringLiteral("auto"));
  ASSERT_EQ(row + 1, static_cast<int>(m_window->projects()->project().blows[0].solutions.size()));
  const std::string second = doc->currentSolution(0);
  ASSERT_NE(second, first);
  const dm::ModelEffects fitted = doc->effects(0, second);
  ASSERT_TRUE(fitted.has(dm::EffectKind::SignalLag)) << "Match auto dropped the ticked effect";
  // Fitted, not held at the tick's start value: the record was generated with a lag, so the gap shrinks.
  const double after =
      m_window->projects()->project().blows[0].solutions[static_cast<std::size_t>(row)].quality.quality;
  EXPECT_LT(after, before) << fitted.describe();
}

}  // namespace
