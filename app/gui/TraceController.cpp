#include "TraceController.h"

#include <exception>

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDockWidget>
#include <QMenu>
#include <QStatusBar>

#include "MainWindow.h"
#include "widgets/ChannelTraces.h"
#include "widgets/MarkerPanel.h"
#include "widgets/TraceView.h"

namespace dm {

TraceController::TraceController(MainWindow* window, QMenu* viewMenu) : QObject(window), m_window(window) {
  m_panel = new MarkerPanel;
  m_dock = new QDockWidget(QStringLiteral("Markers"), window);
  m_dock->setObjectName(QStringLiteral("markersDock"));
  m_dock->setWidget(m_panel);
  window->addDockWidget(Qt::RightDockWidgetArea, m_dock);
  viewMenu->addAction(m_dock->toggleViewAction());

  QMenu* axisMenu = viewMenu->addMenu(QStringLiteral("&Time axis"));
  auto* group = new QActionGroup(this);
  for (int i = 0; i < 2; ++i) {
    QAction* a = axisMenu->addAction(i == 0 ? QStringLiteral("t in &ms") : QStringLiteral("t in &L/c units"));
    a->setCheckable(true);
    a->setChecked(i == 0);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, i] { m_panel->timeAxisBox()->setCurrentIndex(i); });
  }
  connect(m_panel, &MarkerPanel::timeAxisChanged, this, [window, group](TraceView::TimeAxis axis) {
    window->traceView()->setTimeAxis(axis);
    group->actions().at(axis == TraceView::TimeAxis::TravelTimes ? 1 : 0)->setChecked(true);
  });

  connect(window, &MainWindow::blowShown, this, &TraceController::blowShown);
  // Every entry goes through the same path as dragging the marker.
  connect(m_panel, &MarkerPanel::impactEntered, this, [window](double recordTime_s) {
    ConditioningParams p = window->conditioning();
    p.impactTime_s = recordTime_s;
    window->recondition(p);
  });
  connect(m_panel, &MarkerPanel::precompressionEntered, this, [window](double n) {
    ConditioningParams p = window->conditioning();
    p.precompression_N = n;
    window->recondition(p);
  });
  connect(window->traceView(), &TraceView::precompressionMoved, this, [window](double n) {
    ConditioningParams p = window->conditioning();
    p.precompression_N = n;
    window->recondition(p);
  });
  connect(m_panel, &MarkerPanel::tMaxEntered, window, &MainWindow::setTMaxVelocity);
  connect(m_panel, &MarkerPanel::resetImpact, this, [window] {
    ConditioningParams p = window->conditioning();
    p.impactTime_s.reset();
    window->recondition(p);
  });
  connect(m_panel, &MarkerPanel::resetPrecompression, this, [window] {
    ConditioningParams p = window->conditioning();
    p.precompression_N.reset();
    window->recondition(p);
  });
  // t_m is not a conditioning option: conditioning again gives the automatic value.
  connect(m_panel, &MarkerPanel::resetTMax, this, [window] { window->recondition(window->conditioning()); });
  connect(m_panel, &MarkerPanel::averagingChanged, this,
          [window](const std::vector<bool>& force, const std::vector<bool>& motion) {
            ConditioningParams p = window->conditioning();
            p.useForceChannel = force;
            p.useMotionChannel = motion;
            window->recondition(p);
          });
  connect(m_panel, &MarkerPanel::channelVisibilityChanged, window->traceView(), &TraceView::setChannelVisible);
}

void TraceController::setUnitSystem(units::System system) { m_panel->setUnitSystem(system); }

void TraceController::blowShown() {
  if (!m_window->hasRecord()) return;
  const BlowSignals& blow = m_window->blow();
  const ConditioningParams& params = m_window->conditioning();
  double autoTMax = blow.tMaxVelocity_s;
  try {
    TraceView* trace = m_window->traceView();
    const ChannelTraces channels =
        trace->channelIds().isEmpty() ? ChannelTraces::compute(m_window->record(), params, blow) : ChannelTraces{};
    // setBlow() removed the channels of the previous signals; a moved t_m alone keeps them and the zoom.
    // One channel of each kind is the average itself: no separate curves then.
    if (trace->channelIds().isEmpty() && (channels.force_N.size() > 1 || channels.velocity_mps.size() > 1)) {
      trace->setChannels(channels, params.useForceChannel, params.useMotionChannel);
      trace->rescale();
    }
    autoTMax = condition(m_window->record(), params).tMaxVelocity_s;
  } catch (const std::exception& e) {
    m_window->statusBar()->showMessage(QStringLiteral("Channels not shown: %1").arg(e.what()), 10000);
  }
  m_panel->setBlow(blow, params, blow.tMaxVelocity_s != autoTMax);
  m_panel->setChannels(*m_window->traceView(), params);
}

}  // namespace dm
