#include "TraceController.h"

#include <exception>

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>

#include "ProjectDocument.h"
#include "widgets/ChannelTraces.h"
#include "widgets/MarkerPanel.h"
#include "widgets/TraceView.h"

namespace dm {

TraceController::TraceController(ProjectDocument* document, QMainWindow* window, TraceView* trace, QMenu* viewMenu)
    : QObject(window), m_document(document), m_window(window), m_trace(trace) {
  m_panel = new MarkerPanel;
  m_dock = new QDockWidget(QStringLiteral("Markers"), window);
  m_dock->setObjectName(QStringLiteral("markersDock"));
  // In a site the panel scrolls up and down: its 430 px, the minimum of the Results dock it is tabbed with, left
  // the Blows dock above 3 rows at 1366 x 768 (#19). A project's layout keeps the panel itself (a scroll area's
  // size hint moved the right column's split).
  auto* scroll = new QScrollArea(m_dock);
  scroll->setObjectName(QStringLiteral("markersScroll"));
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->hide();
  m_dock->setWidget(m_panel);
  connect(document, &ProjectDocument::siteSessionChanged, this, [this, scroll] {
    const bool inSite = m_document->site() != nullptr;
    if (inSite == (m_dock->widget() == scroll)) return;
    if (inSite) {
      scroll->setMinimumWidth(m_panel->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width());
      scroll->setWidget(m_panel);
      m_dock->setWidget(scroll);
    } else {
      m_dock->setWidget(scroll->takeWidget());
    }
  });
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
  connect(m_panel, &MarkerPanel::timeAxisChanged, this, [this, group](TraceView::TimeAxis axis) {
    m_trace->setTimeAxis(axis);
    group->actions().at(axis == TraceView::TimeAxis::TravelTimes ? 1 : 0)->setChecked(true);
  });

  // Drags and entries take the same path.
  connect(trace, &TraceView::impactMoved, this, [this](double t_s) {
    // The marker sits on the current blow axis; the override is on the record's own axis.
    ConditioningParams p = m_document->conditioning();
    p.impactTime_s = m_document->blow().impactTime_s + t_s;
    recondition(p, QStringLiteral("Move impact"));
  });
  connect(trace, &TraceView::tMaxVelocityMoved, this, [this](double t_s) { m_document->setTMaxVelocity(t_s); });
  connect(m_panel, &MarkerPanel::impactEntered, this, [this](double recordTime_s) {
    ConditioningParams p = m_document->conditioning();
    p.impactTime_s = recordTime_s;
    recondition(p, QStringLiteral("Set impact"));
  });
  connect(m_panel, &MarkerPanel::precompressionEntered, this, [this](double n) {
    ConditioningParams p = m_document->conditioning();
    p.precompression_N = n;
    recondition(p, QStringLiteral("Set S_p"));
  });
  connect(trace, &TraceView::precompressionMoved, this, [this](double n) {
    ConditioningParams p = m_document->conditioning();
    p.precompression_N = n;
    recondition(p, QStringLiteral("Move S_p"));
  });
  connect(m_panel, &MarkerPanel::tMaxEntered, this, [this](double t_s) { m_document->setTMaxVelocity(t_s); });
  connect(m_panel, &MarkerPanel::resetImpact, this, [this] {
    ConditioningParams p = m_document->conditioning();
    p.impactTime_s.reset();
    recondition(p, QStringLiteral("Reset impact"));
  });
  connect(m_panel, &MarkerPanel::resetPrecompression, this, [this] {
    ConditioningParams p = m_document->conditioning();
    p.precompression_N.reset();
    recondition(p, QStringLiteral("Reset S_p"));
  });
  // t_m is not a conditioning option: without a moved t_m, conditioning gives the automatic value.
  connect(m_panel, &MarkerPanel::resetTMax, this, [this] { m_document->setTMaxVelocity(std::nullopt); });
  connect(m_panel, &MarkerPanel::averagingChanged, this,
          [this](const std::vector<bool>& force, const std::vector<bool>& motion) {
            ConditioningParams p = m_document->conditioning();
            p.useForceChannel = force;
            p.useMotionChannel = motion;
            recondition(p, QStringLiteral("Switch channels"));
          });
  connect(m_panel, &MarkerPanel::channelVisibilityChanged, trace, &TraceView::setChannelVisible);
}

void TraceController::setUnitSystem(units::System system) { m_panel->setUnitSystem(system); }

void TraceController::recondition(const ConditioningParams& params, const QString& text) {
  if (!m_document->hasBlow()) return;
  QString error;
  if (m_document->setConditioning(params, text, &error)) return;
  m_trace->setBlow(m_document->blow());  // put the dragged marker back
  blowShown();
  QMessageBox box(QMessageBox::Warning, QStringLiteral("Cannot condition the record"),
                  QStringLiteral("Cannot condition the record."), QMessageBox::Ok, m_window);
  box.setInformativeText(error);
  box.exec();
}

void TraceController::blowShown() {
  if (!m_document->hasBlow()) return;
  const BlowSignals& blow = m_document->blow();
  const ConditioningParams params = m_document->conditioning();
  try {
    const ChannelTraces channels =
        m_trace->channelIds().isEmpty() ? ChannelTraces::compute(m_document->record(), params, blow) : ChannelTraces{};
    // setBlow() removed the channels of the previous signals; a moved t_m alone keeps them and the zoom.
    // One channel of each kind is the average itself: no separate curves then.
    if (m_trace->channelIds().isEmpty() && (channels.force_N.size() > 1 || channels.velocity_mps.size() > 1)) {
      m_trace->setChannels(channels, params.useForceChannel, params.useMotionChannel);
      m_trace->rescale();
    }
  } catch (const std::exception& e) {
    m_window->statusBar()->showMessage(QStringLiteral("Channels not shown: %1").arg(e.what()), 10000);
  }
  m_panel->setBlow(blow, params, m_document->tMaxMoved());
  m_panel->setChannels(*m_trace, params);
}

}  // namespace dm
