#pragma once
//! \file SiteController.h
//! A site file in the workstation (issue #19): File \u2192 Open site\u2026, and the Site dock with the tree of
//! piles and events. Choosing an event lists its blows in the blow navigator (BlowController) and shows
//! the first; the document loads one blow at a time (ProjectDocument::openSite).

#include <cstdint>
#include <functional>

#include <QObject>
#include <QString>

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;

namespace dm {

class ProjectDocument;
class SiteChartsController;
class SiteTree;

//! Observes the document's site (ProjectDocument::site()): the tree follows what the file stores, and
//! what was written to it is reported in the status bar (a failed write in a message box).
class SiteController : public QObject {
  Q_OBJECT

 public:
  //! Asked before the blow shown is replaced (its edits not in the site); false: stay.
  using MayLeaveBlow = std::function<bool()>;

  //! Adds File \u2192 Open site\u2026 to \p fileMenu before \p before; the dock (made when the first site is
  //! opened) goes into \p window, its toggle into \p viewMenu.
  SiteController(ProjectDocument* document, QMainWindow* window, QMenu* fileMenu, QAction* before, QMenu* viewMenu);

  //! Opens the site \p path (no dialog). False with \p error naming the file; nothing changes then.
  bool openSite(const QString& path, QString* error);
  //! Lists event \p eventId's blows and shows the first. False with \p error.
  bool selectEvent(std::int64_t eventId, QString* error);
  //! The Site dock and its tree (nullptr before a site was opened).
  [[nodiscard]] QDockWidget* dock() const { return m_dock; }
  [[nodiscard]] SiteTree* tree() const { return m_tree; }
  //! The Site charts dock under the Site dock: capacity against depth and set-up of the pile listed.
  [[nodiscard]] SiteChartsController* charts() const { return m_charts; }
  //! Set by the window (ProjectController::maybeSave).
  void setMayLeaveBlow(MayLeaveBlow check) { m_mayLeave = std::move(check); }
  //! The docks of the right column: \p blows (the navigator, which lists the event's blows) is brought to the
  //! front when a site opens or closes; with a site both share the column's height and the column is as wide
  //! as for a project, beside the site's docks on the left.
  void setRightDocks(QDockWidget* blows, QDockWidget* results) {
    m_blowsDock = blows;
    m_resultsDock = results;
  }

 Q_SIGNALS:
  //! A site file was opened (for the recent files list).
  void fileUsed(const QString& path);

 private:
  void openWithDialog();
  void ensureDock();
  //! The site's layout: the tree above the charts on the left, the blows above the results on the right.
  void layOutDocks();
  void refreshTree();
  void showMessage(const QString& text);

  ProjectDocument* m_document;
  QMainWindow* m_window;
  QMenu* m_viewMenu;
  QDockWidget* m_dock = nullptr;
  SiteTree* m_tree = nullptr;
  SiteChartsController* m_charts = nullptr;
  QDockWidget* m_blowsDock = nullptr;
  QDockWidget* m_resultsDock = nullptr;
  MayLeaveBlow m_mayLeave;
};

}  // namespace dm
