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
  //! Set by the window (ProjectController::maybeSave).
  void setMayLeaveBlow(MayLeaveBlow check) { m_mayLeave = std::move(check); }

 Q_SIGNALS:
  //! A site file was opened (for the recent files list).
  void fileUsed(const QString& path);

 private:
  void openWithDialog();
  void ensureDock();
  void refreshTree();
  void showMessage(const QString& text);

  ProjectDocument* m_document;
  QMainWindow* m_window;
  QMenu* m_viewMenu;
  QDockWidget* m_dock = nullptr;
  SiteTree* m_tree = nullptr;
  MayLeaveBlow m_mayLeave;
};

}  // namespace dm
