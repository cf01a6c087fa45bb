#pragma once
//! \file SiteChartsController.h
//! The "Site charts" dock of site mode (issue #19): the capacity-vs-depth chart of the pile's initial drive
//! (SiteDepthView) and its set-up over the test events (SiteSetupView), for the pile of the event listed.

#include <cstdint>

#include <QObject>

class QDockWidget;
class QMainWindow;
class QMenu;
class QTabWidget;
class QTimer;

namespace dm {

class ProjectDocument;
class SiteDepthView;
class SiteSetupView;

//! Observes the document's site: the charts follow the pile of the event listed, and a match written into
//! the site (ProjectDocument::siteBlowsChanged) is in them at the next redraw. Redraws are coalesced on a
//! timer (kRedrawInterval_ms), so that a batch of stored matches draws the charts once per interval.
class SiteChartsController : public QObject {
  Q_OBJECT

 public:
  //! At most one redraw in this interval (that of the run monitor's replots).
  static constexpr int kRedrawInterval_ms = 40;

  //! The dock's toggle goes into \p viewMenu once the dock is made (placeBelow()).
  SiteChartsController(ProjectDocument* document, QMainWindow* window, QMenu* viewMenu);

  //! Makes the dock (once) and puts it in the window under \p siteDock; the charts are drawn when it shows.
  void placeBelow(QDockWidget* siteDock);

  //! The dock and its charts (nullptr before the first site).
  [[nodiscard]] QDockWidget* dock() const { return m_dock; }
  [[nodiscard]] QTabWidget* tabs() const { return m_tabs; }
  [[nodiscard]] SiteDepthView* depthView() const { return m_depth; }
  [[nodiscard]] SiteSetupView* setupView() const { return m_setup; }
  //! The pile the charts show (0: none drawn yet).
  [[nodiscard]] std::int64_t pileId() const { return m_pileId; }

 private:
  //! Asks for a redraw: at once when none ran in the last interval, else at its end.
  void scheduleRedraw();
  void redraw();
  void showMessage(const QString& text);

  ProjectDocument* m_document;
  QMainWindow* m_window;
  QMenu* m_viewMenu;
  QDockWidget* m_dock = nullptr;
  QTabWidget* m_tabs = nullptr;
  SiteDepthView* m_depth = nullptr;
  SiteSetupView* m_setup = nullptr;
  QTimer* m_timer = nullptr;
  bool m_pending = false;  //!< the site changed since the charts were drawn
  std::int64_t m_pileId = 0;
};

}  // namespace dm
