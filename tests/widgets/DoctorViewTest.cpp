// DoctorView and DiagnoseRunner on the bundled lag_steel18 record (a hidden signal_lag of 0.2 ms): the plots show
// the Diagnosis arrays in display units with one zone per disagreement window, the candidate table lists the
// engine's ranking with the chosen effect marked, the summary shows MQ before and after, US units scale every
// force by N/kip exactly, and a cancelled run ends promptly without replacing a completed result.
// DM_DOCTOR_SCREENSHOT=path writes the view rendered at 1600 x 1000.

#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <qwt_interval.h>
#include <qwt_plot_curve.h>
#include <qwt_series_data.h>
#include <qwt_text.h>
#include <QAbstractItemModel>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QLabel>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QTextBrowser>
#include <QTimer>

#include "TestHelpers.h"
#include "diagnose/Diagnoser.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "widgets/CandidateTableModel.h"
#include "widgets/DiagnoseRunner.h"
#include "widgets/DoctorView.h"
#include "widgets/GapSummaryTable.h"
#include "widgets/PlotView.h"
#include "widgets/WindowZoneItem.h"

namespace {

constexpr double kNPerKip = 4448.2216152605;
constexpr double kKipPerKN = kNPerKip / 1000.0;  // 4.4482216152605

struct LagCase {
  dm::BlowSignals blow;
  std::shared_ptr<const dm::Diagnosis> diagnosis;
};

dm::BlowSignals lagBlow() {
  return dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/doctor/lag_steel18.csv")));
}

//! One diagnosis for all view tests (a run takes seconds).
const LagCase& lagCase() {
  static const LagCase c = [] {
    LagCase out;
    out.blow = lagBlow();
    out.diagnosis = std::make_shared<const dm::Diagnosis>(dm::diagnose(out.blow));
    return out;
  }();
  return c;
}

//! A view showing the shared diagnosis of its blow.
std::unique_ptr<dm::DoctorView> lagView() {
  auto view = std::make_unique<dm::DoctorView>();
  view->setBlow(lagCase().blow);
  view->setDiagnosis(lagCase().diagnosis);
  return view;
}

const QwtSeriesData<QPointF>& curveData(const dm::PlotView* plot, const char* id) {
  const QwtPlotCurve* c = plot->curve(QString::fromLatin1(id));
  if (!c) throw std::runtime_error(std::string("no curve ") + id);
  return *c->data();
}

//! Expects the curve's samples to be (t in ms, y / yUnit).
void expectCurve(const dm::PlotView* plot, const char* id, const Eigen::VectorXd& t, const Eigen::VectorXd& y,
                 double yUnit) {
  const QwtSeriesData<QPointF>& data = curveData(plot, id);
  ASSERT_EQ(data.size(), static_cast<size_t>(t.size())) << id;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const QPointF p = data.sample(static_cast<size_t>(i));
    ASSERT_TRUE(dm::test::relClose(p.x(), t(i) * 1000.0, 1e-12, 1e-9)) << id << " sample " << i;
    ASSERT_TRUE(dm::test::relClose(p.y(), y(i) / yUnit, 1e-12, 1e-9)) << id << " sample " << i;
  }
}

//! Runs the event loop until \p runner has finished or failed, or \p timeout_ms pass. True on finished().
bool waitFor(dm::DiagnoseRunner& runner, int timeout_ms, QString* error = nullptr) {
  QEventLoop loop;
  bool ok = false;
  QObject::connect(&runner, &dm::DiagnoseRunner::finished, &loop, [&] {
    ok = true;
    loop.quit();
  });
  QObject::connect(&runner, &dm::DiagnoseRunner::failed, &loop, [&](const QString& e) {
    if (error) *error = e;
    loop.quit();
  });
  QTimer::singleShot(timeout_ms, &loop, &QEventLoop::quit);
  loop.exec();
  return ok;
}

TEST(DoctorView, DiagnosisOfTheLagRecordNamesSignalLag) {
  const dm::Diagnosis& d = *lagCase().diagnosis;
  ASSERT_EQ(d.status, dm::DiagnosisStatus::Completed);
  ASSERT_FALSE(d.chosen.empty());
  EXPECT_EQ(d.chosen.effects().front().kind, dm::EffectKind::SignalLag);
  ASSERT_FALSE(d.windows.empty());
  ASSERT_FALSE(d.rounds.empty());
}

TEST(DoctorView, OverlayAndResidualCurvesAreTheDiagnosisArraysInKnAndMs) {
  const auto view = lagView();
  const dm::Diagnosis& d = *lagCase().diagnosis;
  ASSERT_GT(d.t.size(), 100);
  expectCurve(view->overlayPlot(), "measured", d.t, d.measuredForce, 1000.0);
  expectCurve(view->overlayPlot(), "baseline", d.t, d.baselineForce, 1000.0);
  expectCurve(view->overlayPlot(), "final", d.t, d.finalForce, 1000.0);
  expectCurve(view->residualPlot(), "before", d.t, d.measuredForce - d.baselineForce, 1000.0);
  expectCurve(view->residualPlot(), "after", d.t, d.measuredForce - d.finalForce, 1000.0);
  EXPECT_TRUE(view->overlayPlot()->axisTitle(QwtPlot::xBottom).text().contains(QStringLiteral("ms")));
  EXPECT_TRUE(view->overlayPlot()->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("kN")));
  // The final model (with signal_lag) is the better match: its residual is smaller.
  EXPECT_LT((d.measuredForce - d.finalForce).cwiseAbs().mean(), (d.measuredForce - d.baselineForce).cwiseAbs().mean());
}

TEST(DoctorView, OneShadedZonePerWindowWithTheWindowBounds) {
  const auto view = lagView();
  const dm::Diagnosis& d = *lagCase().diagnosis;
  for (const dm::PlotView* plot : {view->overlayPlot(), view->residualPlot()}) {
    const auto zones = dm::DoctorView::windowZones(plot);
    ASSERT_EQ(zones.size(), d.windows.size());
    for (std::size_t w = 0; w < zones.size(); ++w) {
      EXPECT_DOUBLE_EQ(zones[w]->interval().minValue(), d.windows[w].from_s * 1000.0);
      EXPECT_DOUBLE_EQ(zones[w]->interval().maxValue(), d.windows[w].to_s * 1000.0);
      EXPECT_EQ(zones[w]->tag(), QStringLiteral("W%1").arg(w + 1));
      EXPECT_FALSE(zones[w]->caption().isEmpty());
      EXPECT_EQ(zones[w]->title().text(), QString::fromStdString(d.windows[w].meaning));
    }
  }
  // Replacing the diagnosis does not pile up zones.
  view->setDiagnosis(lagCase().diagnosis);
  EXPECT_EQ(dm::DoctorView::windowZones(view->overlayPlot()).size(), d.windows.size());
  view->clear();
  EXPECT_TRUE(dm::DoctorView::windowZones(view->overlayPlot()).empty());
  EXPECT_TRUE(view->overlayPlot()->curveIds().isEmpty());
}

TEST(DoctorView, CandidateTableListsRoundOneInTheEnginesOrderWithTheChosenMarked) {
  const auto view = lagView();
  const dm::Diagnosis& d = *lagCase().diagnosis;
  const dm::CandidateTableModel& m = *view->candidateModel();
  const auto& round1 = d.rounds.front();
  int total = 0;
  for (const auto& r : d.rounds) total += static_cast<int>(r.candidates.size());
  ASSERT_EQ(m.rowCount(), total);
  ASSERT_EQ(round1.chosen, 0);  // signal_lag was added in round 1
  int chosenRows = 0;
  for (int row = 0; row < static_cast<int>(round1.candidates.size()); ++row) {
    const dm::CandidateResult& c = round1.candidates[static_cast<std::size_t>(row)];
    EXPECT_EQ(m.roundOf(row), 1);
    EXPECT_EQ(m.data(m.index(row, dm::CandidateTableModel::kEffect)).toString(),
              QString::fromLatin1(dm::toString(c.effect.kind)));
    EXPECT_EQ(m.data(m.index(row, dm::CandidateTableModel::kScore)).toString(), QString::number(c.score, 'f', 1));
    EXPECT_EQ(m.data(m.index(row, dm::CandidateTableModel::kImprovement)).toString(),
              QStringLiteral("%1 %").arg(100.0 * c.improvement, 0, 'f', 1));
    const QString sig = m.data(m.index(row, dm::CandidateTableModel::kSignificant)).toString();
    EXPECT_EQ(sig, row == round1.chosen ? QStringLiteral("added")
                   : c.significant      ? QStringLiteral("yes")
                                        : QStringLiteral("no"))
        << row;
    const bool chosen = m.data(m.index(row, 0), dm::CandidateTableModel::kChosenRole).toBool();
    EXPECT_EQ(chosen, row == round1.chosen) << row;
    EXPECT_EQ(m.data(m.index(row, 0), Qt::BackgroundRole).isValid(), chosen) << row;
    chosenRows += chosen ? 1 : 0;
  }
  EXPECT_EQ(chosenRows, 1);
  // Rows after round 1 belong to later rounds.
  if (total > static_cast<int>(round1.candidates.size())) {
    EXPECT_EQ(m.roundOf(static_cast<int>(round1.candidates.size())), 2);
  }
  // The chosen signal_lag shows its tau in ms (the truth is 0.2 ms).
  const QString params = m.data(m.index(0, dm::CandidateTableModel::kParameters)).toString();
  EXPECT_TRUE(params.startsWith(QStringLiteral("tau = "))) << params.toStdString();
  EXPECT_TRUE(params.endsWith(QStringLiteral(" ms"))) << params.toStdString();
}

TEST(DoctorView, SummaryShowsTheGapBeforeAndAfter) {
  const auto view = lagView();
  const dm::Diagnosis& d = *lagCase().diagnosis;
  const dm::GapSummaryTable& s = *view->summaryTable();
  using T = dm::GapSummaryTable;
  EXPECT_EQ(s.cellText(T::kRowQuality, T::kBefore), QString::number(d.baselineQuality(), 'f', 4));
  EXPECT_EQ(s.cellText(T::kRowQuality, T::kAfter), QString::number(d.finalQuality(), 'f', 4));
  EXPECT_EQ(s.cellText(T::kRowE1, T::kBefore), QStringLiteral("%1 kN").arg(d.baseline.quality.e1 / 1000.0, 0, 'f', 1));
  EXPECT_EQ(s.cellText(T::kRowE3, T::kAfter), QStringLiteral("%1 kN").arg(d.final.quality.e3 / 1000.0, 0, 'f', 1));
  EXPECT_EQ(s.cellText(T::kRowCapacity, T::kBefore),
            QStringLiteral("%1 kN").arg(d.baseline.capacity() / 1000.0, 0, 'f', 0));
  EXPECT_EQ(s.cellText(T::kRowCapacity, T::kAfter),
            QStringLiteral("%1 kN").arg(d.final.capacity() / 1000.0, 0, 'f', 0));
  EXPECT_EQ(s.cellText(T::kRowShaft, T::kAfter),
            QStringLiteral("%1 kN").arg(d.final.shaftCapacity() / 1000.0, 0, 'f', 0));
  EXPECT_EQ(s.cellText(T::kRowToe, T::kBefore),
            QStringLiteral("%1 kN").arg(d.baseline.toeCapacity() / 1000.0, 0, 'f', 0));
  ASSERT_EQ(s.rowCount(), T::kFirstWindowRow + static_cast<int>(d.windowResiduals.size()));
  for (std::size_t w = 0; w < d.windowResiduals.size(); ++w) {
    const int row = T::kFirstWindowRow + static_cast<int>(w);
    EXPECT_EQ(s.cellText(row, T::kBefore),
              QStringLiteral("%1 kN").arg(d.windowResiduals[w].meanAbsBefore_N / 1000.0, 0, 'f', 1));
    EXPECT_EQ(s.cellText(row, T::kAfter),
              QStringLiteral("%1 kN").arg(d.windowResiduals[w].meanAbsAfter_N / 1000.0, 0, 'f', 1));
  }
  EXPECT_EQ(view->explanationBrowser()->toPlainText(), QString::fromStdString(d.explanation));
  EXPECT_TRUE(view->headlineLabel()->text().contains(QStringLiteral("signal_lag")));
}

TEST(DoctorView, UsUnitsShowKipAndScaleForcesByTheExactFactor) {
  const auto view = lagView();
  const dm::Diagnosis& d = *lagCase().diagnosis;
  struct Probe {
    const dm::PlotView* plot;
    const char* id;
  };
  const Probe probes[] = {{view->overlayPlot(), "measured"},
                          {view->overlayPlot(), "baseline"},
                          {view->overlayPlot(), "final"},
                          {view->residualPlot(), "before"},
                          {view->residualPlot(), "after"}};
  std::vector<std::vector<QPointF>> si;
  for (const Probe& p : probes) {
    const auto& data = curveData(p.plot, p.id);
    std::vector<QPointF> pts;
    for (size_t i = 0; i < data.size(); ++i) pts.push_back(data.sample(i));
    si.push_back(pts);
  }
  view->setUnitSystem(dm::units::System::US);
  // Issue #20: the explanation's words follow the tables' units.
  const QString words = view->explanationBrowser()->toPlainText();
  EXPECT_TRUE(words.contains(QStringLiteral(" kip"))) << words.toStdString();
  EXPECT_FALSE(words.contains(QStringLiteral(" kN"))) << words.toStdString();
  EXPECT_FALSE(words.contains(QStringLiteral("plausible"))) << words.toStdString();
  EXPECT_EQ(view->params().units, dm::units::System::US);
  for (const dm::PlotView* plot : {view->overlayPlot(), view->residualPlot()}) {
    EXPECT_TRUE(plot->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("kip")));
    EXPECT_FALSE(plot->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("kN")));
    EXPECT_TRUE(plot->axisTitle(QwtPlot::xBottom).text().contains(QStringLiteral("ms")));
  }
  for (std::size_t k = 0; k < std::size(probes); ++k) {
    const auto& data = curveData(probes[k].plot, probes[k].id);
    ASSERT_EQ(data.size(), si[k].size());
    for (size_t i = 0; i < data.size(); ++i) {
      const QPointF us = data.sample(i);
      ASSERT_DOUBLE_EQ(us.x(), si[k][i].x());
      ASSERT_TRUE(dm::test::relClose(si[k][i].y(), us.y() * kKipPerKN, 1e-12, 1e-12)) << probes[k].id << " " << i;
    }
  }
  using T = dm::GapSummaryTable;
  EXPECT_EQ(view->summaryTable()->cellText(T::kRowCapacity, T::kBefore),
            QStringLiteral("%1 kip").arg(d.baseline.capacity() / kNPerKip, 0, 'f', 0));
  const auto* m = view->candidateModel();
  EXPECT_TRUE(
      m->headerData(dm::CandidateTableModel::kCapacity, Qt::Horizontal).toString().contains(QStringLiteral("kip")));
  // Zones stay on the time axis.
  const auto zones = dm::DoctorView::windowZones(view->overlayPlot());
  ASSERT_EQ(zones.size(), d.windows.size());
  EXPECT_DOUBLE_EQ(zones.front()->interval().minValue(), d.windows.front().from_s * 1000.0);
  view->setUnitSystem(dm::units::System::SI);
  EXPECT_TRUE(view->overlayPlot()->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("kN")));
}

TEST(DoctorView, WithoutASignificantEffectTheBaseModelSuffices) {
  // The lag diagnosis with its choice undone: what the view shows for a record without a hidden effect.
  auto none = std::make_shared<dm::Diagnosis>(*lagCase().diagnosis);
  none->rounds.resize(1);
  none->rounds.front().chosen = -1;
  for (auto& c : none->rounds.front().candidates) c.significant = false;
  none->chosen = dm::ModelEffects{};
  none->final = none->baseline;
  none->finalForce = none->baselineForce;
  dm::DoctorView view;
  view.setDiagnosis(none);
  EXPECT_TRUE(view.headlineLabel()->text().contains(QStringLiteral("No effect is significant")));
  const auto* m = view.candidateModel();
  ASSERT_EQ(m->rowCount(), static_cast<int>(none->rounds.front().candidates.size()));
  for (int row = 0; row < m->rowCount(); ++row) {
    EXPECT_FALSE(m->isChosen(row));
    EXPECT_EQ(m->data(m->index(row, dm::CandidateTableModel::kSignificant)).toString(), QStringLiteral("no"));
  }
  using T = dm::GapSummaryTable;
  EXPECT_EQ(view.summaryTable()->cellText(T::kRowQuality, T::kBefore),
            view.summaryTable()->cellText(T::kRowQuality, T::kAfter));
  EXPECT_TRUE(view.overlayPlot()->curve(QStringLiteral("final"))->title().text().contains(QStringLiteral("no effect")));
  // Without a blow there are no t_m markers and nothing to diagnose.
  EXPECT_FALSE(view.overlayPlot()->hasMarker(QStringLiteral("t_m")));
  EXPECT_FALSE(view.diagnoseButton()->isEnabled());
  EXPECT_FALSE(view.startDiagnosis());
}

TEST(DoctorView, RendersTheLagDiagnosisAt1600x1000) {
  const auto view = lagView();
  view->resize(1600, 1000);
  view->show();
  QCoreApplication::processEvents();
  const QImage image = view->grab().toImage();
  ASSERT_EQ(image.size(), QSize(1600, 1000));
  if (const char* path = std::getenv("DM_DOCTOR_SCREENSHOT"); path && *path) {
    EXPECT_TRUE(image.save(QString::fromLocal8Bit(path)));
  }
}

TEST(DoctorView, DiagnoseButtonRunsOnTheBlowAndCancelEndsTheRun) {
  dm::DoctorView view;
  EXPECT_FALSE(view.diagnoseButton()->isEnabled());
  view.setBlow(lagCase().blow);
  EXPECT_TRUE(view.diagnoseButton()->isEnabled());
  EXPECT_FALSE(view.cancelButton()->isEnabled());
  view.diagnoseButton()->click();
  EXPECT_TRUE(view.runner()->isRunning());
  EXPECT_FALSE(view.diagnoseButton()->isEnabled());
  EXPECT_TRUE(view.cancelButton()->isEnabled());
  view.cancelButton()->click();
  ASSERT_TRUE(waitFor(*view.runner(), 5000));
  EXPECT_TRUE(view.diagnoseButton()->isEnabled());
  EXPECT_FALSE(view.cancelButton()->isEnabled());
  // Nothing was shown before: the partial (cancelled) result is.
  ASSERT_TRUE(view.diagnosis());
  EXPECT_EQ(view.diagnosis()->status, dm::DiagnosisStatus::Cancelled);
  EXPECT_TRUE(view.headlineLabel()->text().contains(QStringLiteral("ancelled")));
}

TEST(DiagnoseRunner, CancelRightAfterStartFinishesQuicklyAndKeepsTheCompletedResult) {
  const dm::BlowSignals blow = lagCase().blow;
  dm::DiagnoseRunner runner;
  // A short complete run first: one candidate, one round.
  dm::DiagnoseParams quick;
  quick.candidates = {dm::EffectKind::SignalLag};
  quick.maxRounds = 1;
  double lastFraction = -1.0;
  QObject::connect(&runner, &dm::DiagnoseRunner::progressChanged, &runner,
                   [&](double f, const QString&) { lastFraction = f; });
  ASSERT_TRUE(runner.start(blow, quick));
  EXPECT_TRUE(runner.isRunning());
  EXPECT_FALSE(runner.start(blow, quick)) << "one diagnosis at a time";
  ASSERT_TRUE(waitFor(runner, 60000));
  ASSERT_TRUE(runner.lastDiagnosis());
  ASSERT_EQ(runner.lastDiagnosis()->status, dm::DiagnosisStatus::Completed);
  EXPECT_DOUBLE_EQ(lastFraction, 1.0);
  const std::shared_ptr<const dm::Diagnosis> completed = runner.lastDiagnosis();

  ASSERT_TRUE(runner.start(blow));
  runner.cancel();
  QElapsedTimer timer;
  timer.start();
  ASSERT_TRUE(waitFor(runner, 5000)) << "finished() within 5 s of cancel()";
  EXPECT_LT(timer.elapsed(), 5000);
  EXPECT_FALSE(runner.isRunning());
  ASSERT_TRUE(runner.lastRunDiagnosis());
  EXPECT_NE(runner.lastRunDiagnosis(), completed);
  EXPECT_TRUE(runner.lastRunCancelled());
  EXPECT_EQ(runner.lastRunDiagnosis()->status, dm::DiagnosisStatus::Cancelled);
  EXPECT_EQ(runner.lastDiagnosis(), completed) << "a cancelled run leaves the completed result untouched";
  EXPECT_EQ(runner.lastDiagnosis()->status, dm::DiagnosisStatus::Completed);
}

TEST(DiagnoseRunner, BadParametersAreReportedNotThrown) {
  dm::DiagnoseRunner runner;
  dm::DiagnoseParams bad;
  bad.elements = 1;  // refused by DiagnoseParams::validate
  ASSERT_TRUE(runner.start(lagCase().blow, bad));
  QString error;
  EXPECT_FALSE(waitFor(runner, 10000, &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_FALSE(runner.isRunning());
  EXPECT_FALSE(runner.lastDiagnosis());
}

}  // namespace
