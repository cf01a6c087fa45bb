#include "SiteController.h"

#include <algorithm>
#include <exception>
#include <utility>
#include <vector>

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>

#include "ProjectDocument.h"
#include "SiteChartsController.h"
#include "SiteSession.h"
#include "widgets/SiteTree.h"

namespace dm {

SiteController::SiteController(ProjectDocument* document, QMainWindow* window, QMenu* fileMenu, QAction* before,
                               QMenu* viewMenu)
    : QObject(window), m_document(document), m_window(window), m_viewMenu(viewMenu) {
  auto* open = new QAction(QStringLiteral("Open &site\u2026"), this);
  open->setObjectName(QStringLiteral("actionOpenSite"));
  open->setStatusTip(QStringLiteral("Open a site file (.dmsite): its piles, test events and blows"));
  connect(open, &QAction::triggered, this, &SiteController::openWithDialog);
  fileMenu->insertAction(before, open);

  connect(document, &ProjectDocument::siteSessionChanged, this, [this] {
    if (m_document->site()) {
      ensureDock();
      refreshTree();
      m_dock->show();
      // Once every controller has heard of the site (the Markers dock scrolls in a site, lifting its minimum).
      QTimer::singleShot(0, this, &SiteController::layOutDocks);
    } else if (m_dock) {
      m_tree->setSite({});
      m_dock->hide();  // a project or a record is edited now
    }
    if (m_blowsDock) m_blowsDock->raise();
  });
  connect(document, &ProjectDocument::siteBlowsChanged, this, &SiteController::refreshTree);  // matched counts
  connect(document, &ProjectDocument::unitSystemChanged, this, [this](units::System system) {
    if (m_tree) m_tree->setUnitSystem(system);
  });
  connect(document, &ProjectDocument::siteWritten, this, &SiteController::showMessage);
  connect(document, &ProjectDocument::siteWriteFailed, this, [this](const QString& error) {
    QMessageBox::warning(m_window, QStringLiteral("Cannot write to the site"),
                         error + QStringLiteral("\n\nThe edit is kept in the blow shown, not in the site."));
  });
  m_charts = new SiteChartsController(document, window, viewMenu);  // hears of a site after the tree does
}

void SiteController::ensureDock() {
  if (m_dock) return;
  // Made on the first site: a dock in the window before then would change the layout of every session.
  m_tree = new SiteTree;
  m_tree->setUnitSystem(m_document->unitSystem());
  m_dock = new QDockWidget(QStringLiteral("Site"), m_window);
  m_dock->setObjectName(QStringLiteral("siteDock"));
  m_dock->setWidget(m_tree);
  m_window->addDockWidget(Qt::LeftDockWidgetArea, m_dock);
  m_viewMenu->addAction(m_dock->toggleViewAction());
  m_charts->placeBelow(m_dock);
  connect(m_tree, &SiteTree::eventSelected, this, [this](std::int64_t eventId) {
    QString error;
    if (!selectEvent(eventId, &error)) {
      if (!error.isEmpty()) QMessageBox::warning(m_window, QStringLiteral("Cannot show the event"), error);
      if (const SiteSession* site = m_document->site()) m_tree->setCurrentEvent(site->event().id);
    }
  });
}

void SiteController::layOutDocks() {
  if (!m_document->site()) return;
  // Left: the four columns of an event (at 1920 px a little more, for the charts); the charts get the larger
  // share of the height: the tree scrolls through its piles, a chart cannot.
  m_window->resizeDocks({m_dock}, {std::max(m_tree->minimumWidth(), m_window->width() * 22 / 100)}, Qt::Horizontal);
  m_window->resizeDocks({m_dock, m_charts->dock()}, {2, 3}, Qt::Vertical);
  if (!m_blowsDock || !m_resultsDock) return;
  // Right: the blows listed (four rows at 1366 x 768; 2 : 3 left three) and the results of the one shown, halves;
  // as wide as for a project (the results' ranges in full), at 1366 px the central area's minimum leaves the
  // column about 450 px.
  m_window->resizeDocks({m_blowsDock, m_resultsDock}, {1, 1}, Qt::Vertical);
  m_window->resizeDocks({m_blowsDock}, {std::max(490, m_window->width() * 28 / 100)}, Qt::Horizontal);
}

void SiteController::refreshTree() {
  const SiteSession* site = m_document->site();
  if (!site || !m_tree) return;
  std::vector<SiteTree::PileEvents> piles;
  try {
    for (const SitePileSummary& p : site->database().listPiles()) piles.emplace_back(p, site->database().events(p.id));
  } catch (const std::exception& e) {
    showMessage(QStringLiteral("Cannot list the site: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  m_tree->setSite(std::move(piles));
  m_tree->setCurrentEvent(site->event().id);
  m_dock->setWindowTitle(QStringLiteral("Site: %1").arg(QString::fromStdString(site->header().name)));
}

bool SiteController::openSite(const QString& path, QString* error) {
  if (!m_document->openSite(path, error)) return false;
  Q_EMIT fileUsed(path);
  showMessage(QStringLiteral("Opened site %1: edits are written to it at once.").arg(path));
  return true;
}

bool SiteController::selectEvent(std::int64_t eventId, QString* error) {
  const SiteSession* site = m_document->site();
  if (!site) return false;
  if (site->event().id == eventId) return true;
  if (m_mayLeave && !m_mayLeave()) {
    if (error) error->clear();  // the user chose to stay
    return false;
  }
  return m_document->selectSiteEvent(eventId, error);
}

void SiteController::openWithDialog() {
  if (m_mayLeave && !m_mayLeave()) return;
  const QString path = QFileDialog::getOpenFileName(m_window, QStringLiteral("Open site"), QString(),
                                                    QStringLiteral("DeltaMatch sites (*.dmsite);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openSite(path, &error)) {
    QMessageBox box(QMessageBox::Warning, QStringLiteral("Cannot open site"), QStringLiteral("Cannot open site."),
                    QMessageBox::Ok, m_window);
    box.setInformativeText(error);
    box.exec();
  }
}

void SiteController::showMessage(const QString& text) {
  if (QStatusBar* bar = m_window->statusBar()) bar->showMessage(text, 10000);
}

}  // namespace dm
