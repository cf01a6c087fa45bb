// Trace view §2 in the main window: channels, per-channel averaging, numeric marker entry and reset,
// the cursor readout and the channel switches in the project.
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QStatusBar>

#include "GuiFixture.h"
#include "ProjectController.h"
#include "TraceController.h"
#include "delta/DeltaCurves.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "widgets/DeltaView.h"
#include "widgets/MarkerPanel.h"
#include "widgets/TraceView.h"

namespace {

using dm::test::curveY;

class TraceChannels : public dm::test::GuiFixture {
 protected:
  bool openMixed() {
    QString error;
    const bool ok = m_window->openFile(source("data/f60_mixed.csv"), &error);
    EXPECT_TRUE(ok) << error.toStdString();
    return ok;
  }
  dm::MarkerPanel* panel() const { return m_window->traces()->panel(); }
  static dm::Record mixed() { return dm::RecordReader().readFile(dm::test::sourcePath("data/f60_mixed.csv")); }
};

TEST_F(TraceChannels, ChannelCurvesAreShownAndCanBeToggledFromThePanel) {
  ASSERT_TRUE(openMixed());
  dm::TraceView* trace = m_window->traceView();
  EXPECT_EQ(trace->channelIds(), (QStringList{"F1", "F2", "Zv1", "Zv2"}));
  QCheckBox* show = panel()->showBox("Zv1");
  ASSERT_NE(show, nullptr);
  EXPECT_TRUE(show->isChecked());
  show->setChecked(false);
  EXPECT_FALSE(trace->channelVisible("Zv1"));
  EXPECT_TRUE(trace->channelVisible("Zv2"));
}

TEST_F(TraceChannels, SwitchingAveragingOffForF2ShowsF1AndChangesSpAndDelta) {
  ASSERT_TRUE(openMixed());
  const dm::BlowSignals before = m_window->blow();
  const std::vector<double> delta0 = curveY(m_window->deltaView(), QStringLiteral("Delta"));
  QCheckBox* avg = panel()->averageBox("F2");
  ASSERT_NE(avg, nullptr);
  avg->setChecked(false);
  QCoreApplication::processEvents();
  EXPECT_EQ(m_window->conditioning().useForceChannel, (std::vector<bool>{true, false}));
  dm::ConditioningParams only1;
  only1.useForceChannel = {true, false};
  only1.useMotionChannel = {true, true};
  const dm::BlowSignals expected = dm::condition(mixed(), only1);
  EXPECT_EQ(m_window->blow().force, expected.force);
  EXPECT_EQ(m_window->blow().precompression_N, expected.precompression_N);
  EXPECT_NE(m_window->blow().precompression_N, before.precompression_N) << "S_p must follow F1 alone";
  const std::vector<double> delta1 = curveY(m_window->deltaView(), QStringLiteral("Delta"));
  const dm::MeasuredDelta md = dm::measuredDelta(expected);
  ASSERT_EQ(delta1.size(), static_cast<std::size_t>(md.delta.size()));
  double change = 0.0;
  for (std::size_t k = 0; k < delta1.size(); ++k) {
    EXPECT_NEAR(delta1[k], md.delta(static_cast<Eigen::Index>(k)) / 1e3, 1e-9);
    if (k < delta0.size()) change = std::max(change, std::abs(delta1[k] - delta0[k]));
  }
  EXPECT_GT(change, 0.1);
  // The last averaged force channel cannot be switched off.
  EXPECT_FALSE(panel()->averageBox("F1")->isEnabled());
  EXPECT_TRUE(m_window->projects()->modified());
  EXPECT_EQ(m_window->projects()->project().blows[0].useForceChannel, (std::vector<bool>{true, false}));
}

TEST_F(TraceChannels, NumericEntryEqualsDraggingAndResetRestoresTheAutomaticValues) {
  ASSERT_TRUE(openMixed());
  const dm::BlowSignals automatic = m_window->blow();
  // Impact: dragging 0.3 ms later ...
  Q_EMIT m_window->traceView()->markerReleased(dm::TraceView::kImpact, 0.3);
  const dm::BlowSignals dragged = m_window->blow();
  ASSERT_TRUE(panel()->resetImpactButton()->isEnabled());
  panel()->resetImpactButton()->click();
  EXPECT_EQ(m_window->blow().impactTime_s, automatic.impactTime_s);
  EXPECT_EQ(m_window->blow().precompression_N, automatic.precompression_N);
  EXPECT_EQ(m_window->blow().force, automatic.force);
  EXPECT_FALSE(m_window->conditioning().impactTime_s);
  // ... equals typing the same record time (ms) into the panel.
  panel()->impactBox()->setValue(dragged.impactTime_s * 1e3);
  EXPECT_NEAR(m_window->blow().impactTime_s, dragged.impactTime_s, 1e-9);
  EXPECT_NEAR(m_window->blow().precompression_N, dragged.precompression_N, 1e-6 * std::abs(dragged.precompression_N));
  panel()->resetImpactButton()->click();

  // S_p: typed in kN equals the override through the conditioning (same path as dragging the level).
  panel()->precompressionBox()->setValue(250.0);
  ASSERT_TRUE(m_window->conditioning().precompression_N);
  EXPECT_DOUBLE_EQ(*m_window->conditioning().precompression_N, 250e3);
  EXPECT_DOUBLE_EQ(m_window->blow().precompression_N, 250e3);
  dm::ConditioningParams sp;
  sp.precompression_N = 250e3;
  EXPECT_EQ(m_window->blow().force, dm::condition(mixed(), sp).force);
  panel()->resetPrecompressionButton()->click();
  EXPECT_EQ(m_window->blow().precompression_N, automatic.precompression_N);
  Q_EMIT m_window->traceView()->precompressionMoved(250e3);  // the drag ends here
  EXPECT_DOUBLE_EQ(m_window->blow().precompression_N, 250e3);
  panel()->resetPrecompressionButton()->click();

  // t_m: entry and drag give the same blow and Delta curve; reset gives the automatic t_m.
  const double tm = automatic.tMaxVelocity_s + 0.5e-3;
  panel()->tMaxBox()->setValue(tm * 1e3);
  EXPECT_NEAR(m_window->blow().tMaxVelocity_s, tm, 1e-9);
  EXPECT_NEAR(m_window->traceView()->markerTime(dm::TraceView::kTMax).value(), tm, 1e-9);
  const std::vector<double> deltaEntered = curveY(m_window->deltaView(), QStringLiteral("Delta"));
  EXPECT_TRUE(panel()->resetTMaxButton()->isEnabled());
  panel()->resetTMaxButton()->click();
  EXPECT_EQ(m_window->blow().tMaxVelocity_s, automatic.tMaxVelocity_s);
  Q_EMIT m_window->traceView()->markerReleased(dm::TraceView::kTMax, m_window->traceView()->displayX(tm));
  EXPECT_NEAR(m_window->blow().tMaxVelocity_s, tm, 1e-12);
  const std::vector<double> deltaDragged = curveY(m_window->deltaView(), QStringLiteral("Delta"));
  ASSERT_EQ(deltaDragged.size(), deltaEntered.size());
  for (std::size_t k = 0; k < deltaDragged.size(); ++k) EXPECT_NEAR(deltaDragged[k], deltaEntered[k], 1e-6);
  panel()->resetTMaxButton()->click();
  EXPECT_EQ(m_window->blow().tMaxVelocity_s, automatic.tMaxVelocity_s);
  EXPECT_EQ(m_window->blow().force, automatic.force);
}

TEST_F(TraceChannels, DockTimesNameTheirBaseAndAnEnteredTmLandsOnThePlotsAtThatTime) {
  ASSERT_TRUE(openMixed());
  // Labels: the impact on the record's clock, t_m after impact (t = 0 at impact, as the plots show).
  auto label = [](const QWidget* field) {
    for (const QFormLayout* form : field->window()->findChildren<QFormLayout*>())
      for (const QWidget* w = field; w; w = w->parentWidget())
        if (auto* l = qobject_cast<QLabel*>(form->labelForField(const_cast<QWidget*>(w)))) return l->text();
    return QString();
  };
  EXPECT_TRUE(label(panel()->impactBox()).contains(QStringLiteral("record clock")));
  EXPECT_TRUE(label(panel()->tMaxBox()).contains(QStringLiteral("after impact")));
  const dm::BlowSignals& b = m_window->blow();
  EXPECT_NEAR(panel()->impactBox()->value(), b.impactTime_s * 1e3, 1e-4);
  EXPECT_NEAR(panel()->tMaxBox()->value(), b.tMaxVelocity_s * 1e3, 1e-4);
  EXPECT_GT(b.impactTime_s, b.tMaxVelocity_s) << "f60_mixed has its impact late on its own clock";
  dm::TraceView* trace = m_window->traceView();
  EXPECT_EQ(trace->markerValue(dm::TraceView::kImpact).value(), 0.0);
  // A t_m typed in ms after impact is at that x (ms) on the traces and the Delta view, 2L/c before its
  // t_m + 2L/c marker, which the L/c axis of both plots reads 2 further right.
  const double tm_ms = std::round(b.tMaxVelocity_s * 1e4 + 3.0) / 10.0;
  panel()->tMaxBox()->setValue(tm_ms);
  EXPECT_NEAR(trace->markerValue(dm::TraceView::kTMax).value(), tm_ms, 1e-9);
  EXPECT_NEAR(m_window->deltaView()->markerValue(dm::DeltaView::kTMax).value(), tm_ms, 1e-9);
  for (dm::PlotView* p : {static_cast<dm::PlotView*>(trace), static_cast<dm::PlotView*>(m_window->deltaView())}) {
    ASSERT_TRUE(p->axisEnabled(QwtPlot::xTop));
    EXPECT_NEAR(p->travelTimeAxis(), m_window->blow().travelTime_s * 1e3, 1e-9);
    EXPECT_NEAR(p->markerValue(dm::TraceView::kTMaxPlus2L).value() / p->travelTimeAxis() -
                    p->markerValue(dm::TraceView::kTMax).value() / p->travelTimeAxis(),
                2.0, 1e-9);
  }
}

TEST_F(TraceChannels, TimeAxisComboSwitchesToTravelTimes) {
  ASSERT_TRUE(openMixed());
  const dm::BlowSignals& b = m_window->blow();
  panel()->timeAxisBox()->setCurrentIndex(1);
  EXPECT_EQ(m_window->traceView()->timeAxis(), dm::TraceView::TimeAxis::TravelTimes);
  EXPECT_NEAR(m_window->traceView()->markerValue(dm::TraceView::kTMaxPlus2L).value(),
              b.tMaxVelocity_s / b.travelTime_s + 2.0, 1e-9);
}

TEST_F(TraceChannels, ReadoutLabelShowsTFAndZvAtTheCursor) {
  ASSERT_TRUE(openMixed());
  const dm::BlowSignals& b = m_window->blow();
  const double t = 0.5 * (b.t[b.impactIndex() + 40] + b.t[b.impactIndex() + 41]);
  Q_EMIT m_window->traceView()->cursorMoved(t * 1e3, 0.0);
  QLabel* readout = nullptr;
  for (QLabel* l : m_window->statusBar()->findChildren<QLabel*>())
    if (l->text().startsWith(QStringLiteral("t = "))) readout = l;
  ASSERT_NE(readout, nullptr);
  const QString text = readout->text();
  EXPECT_TRUE(text.contains(QStringLiteral("F = %1 kN").arg(b.interpolate(b.force, t) / 1e3, 0, 'f', 1)))
      << text.toStdString();
  EXPECT_TRUE(text.contains(
      QStringLiteral("Z\u00B7v = %1 kN").arg(b.impedance_Nspm * b.interpolate(b.velocity, t) / 1e3, 0, 'f', 1)))
      << text.toStdString();
}

TEST_F(TraceChannels, ChannelSwitchesSurviveSaveAndReopen) {
  ASSERT_TRUE(openMixed());
  panel()->averageBox("Zv2")->setChecked(false);
  QCoreApplication::processEvents();
  const dm::BlowSignals edited = m_window->blow();
  QString error;
  const QString path = dir("switches.dmproj");
  ASSERT_TRUE(m_window->projects()->saveProject(path, &error)) << error.toStdString();
  newWindow();
  ASSERT_TRUE(m_window->openFile(path, &error)) << error.toStdString();
  EXPECT_EQ(m_window->conditioning().useMotionChannel, (std::vector<bool>{true, false}));
  EXPECT_EQ(m_window->blow().velocity, edited.velocity);
  EXPECT_FALSE(panel()->averageBox("Zv2")->isChecked());
}

}  // namespace
