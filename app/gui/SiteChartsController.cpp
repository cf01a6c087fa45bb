#include "SiteChartsController.h"

#include <exception>

#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>

#include "ProjectDocument.h"
#include "SiteSession.h"
#include "site/SetupAnalysis.h"
#include "site/SiteCapacityProfile.h"
#include "widgets/SiteDepthView.h"
#include "widgets/SiteSetupView.h"

namespace dm {

SiteChartsController::SiteChartsController(ProjectDocument* document, QMainWindow* window, QMenu* viewMenu)
    : QObject(window), m_document(document), m_window(window), m_viewMenu(viewMenu) {
  m_timer = new QTimer(this);
  m_timer->setSingleShot(true);
  m_timer->setInterval(kRedrawInterval_ms);
  connect(m_timer, &QTimer::timeout, this, [this] {
    if (!m_pending) return;  // quiet: the next change is drawn at once
    redraw();
    m_timer->start();
  });
  connect(document, &ProjectDocument::siteSessionChanged, this, [this] {
    if (!m_dock) return;  // placeBelow() comes with the first site
    if (m_document->site()) {
      m_dock->show();
      scheduleRedraw();
    } else {
      m_dock->hide();  // a project or a record is edited now
      m_pileId = 0;
    }
  });
  // Another event (maybe of another pile) or a match stored in the site: both come as siteBlowsChanged.
  connect(document, &ProjectDocument::siteBlowsChanged, this, &SiteChartsController::scheduleRedraw);
  connect(document, &ProjectDocument::unitSystemChanged, this, [this](units::System system) {
    if (!m_dock) return;
    m_depth->setUnitSystem(system);
    m_setup->setUnitSystem(system);
  });
}

void SiteChartsController::placeBelow(QDockWidget* siteDock) {
  if (m_dock) return;
  m_depth = new SiteDepthView;
  m_depth->setObjectName(QStringLiteral("siteDepthView"));
  m_depth->setCompact(true);
  m_depth->setUnitSystem(m_document->unitSystem());
  m_setup = new SiteSetupView;
  m_setup->setObjectName(QStringLiteral("siteSetupView"));
  m_setup->setCompact(true);
  m_setup->setUnitSystem(m_document->unitSystem());
  for (PlotView* view : {static_cast<PlotView*>(m_depth), static_cast<PlotView*>(m_setup)})
    view->setMinimumHeight(200);  // the dock shares the left column with the site's tree
  m_tabs = new QTabWidget;
  m_tabs->setObjectName(QStringLiteral("siteChartTabs"));
  m_tabs->addTab(m_depth, QStringLiteral("Capacity vs depth"));
  m_tabs->addTab(m_setup, QStringLiteral("Setup"));
  m_tabs->setTabToolTip(0,
                        QStringLiteral("R_o, shaft and toe of the matched blows of the pile's end of drive, by depth"));
  m_tabs->setTabToolTip(1, QStringLiteral("R_o, shaft and toe of each test event of the pile, by days since the end of "
                                          "drive, with the setup factor"));
  m_dock = new QDockWidget(QStringLiteral("Site charts"), m_window);
  m_dock->setObjectName(QStringLiteral("siteChartsDock"));
  m_dock->setWidget(m_tabs);
  m_window->splitDockWidget(siteDock, m_dock, Qt::Vertical);
  m_viewMenu->addAction(m_dock->toggleViewAction());
  // A hidden dock is not drawn; what changed meanwhile is drawn when it shows again.
  connect(m_dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible && m_pending && !m_timer->isActive()) redraw();
  });
  m_pending = true;
}

void SiteChartsController::scheduleRedraw() {
  m_pending = true;
  if (!m_dock || m_timer->isActive()) return;  // drawn at the end of the interval
  redraw();
  m_timer->start();
}

void SiteChartsController::redraw() {
  const SiteSession* site = m_document->site();
  if (!site || !m_dock || !m_dock->isVisible()) return;  // stays pending
  m_pending = false;
  const std::int64_t pileId = site->event().pileId;
  try {
    SiteCapacityProfile profile = SiteCapacityProfile::of(site->database(), pileId);
    const std::optional<double> required = profile.requiredCapacity_N;
    const std::string pileName = profile.pileName;
    m_depth->setProfile(std::move(profile));
    m_setup->setAnalysis(pileName, SetupAnalysis(site->database().eventResults(pileId)), required);
  } catch (const std::exception& e) {
    showMessage(QStringLiteral("Cannot chart the pile: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  m_pileId = pileId;
}

void SiteChartsController::showMessage(const QString& text) {
  if (QStatusBar* bar = m_window->statusBar()) bar->showMessage(text, 10000);
}

}  // namespace dm
