#pragma once
//! \file ProjectReportController.h
//! File → Export project report (issue #20): one PDF of every blow, or of the blows selected in the Blows
//! dock, each with its chosen solution, with the project's title block and summary, in the units of
//! View → Units. The export is exportProjectReport() (no dialog); the dialog is exportWithDialog().

#include <functional>
#include <vector>

#include <QObject>
#include <QString>

class QAction;
class QMainWindow;
class QMenu;

namespace dm {

class ProjectDocument;

class ProjectReportController : public QObject {
  Q_OBJECT

 public:
  //! The blows selected in the window (0-based; empty or one: the whole project is reported).
  using SelectedBlows = std::function<std::vector<int>()>;

  //! Inserts File → Export project report… into \p fileMenu before \p before.
  ProjectReportController(ProjectDocument* document, QMainWindow* window, QMenu* fileMenu, QAction* before,
                          SelectedBlows selectedBlows);

  //! Writes the project report of \p blows (0-based; empty: every blow) to \p path. False with \p error
  //! when no blow has a solution, a blow cannot be analysed or the file cannot be written.
  bool exportProjectReport(const QString& path, const std::vector<int>& blows, QString* error);
  //! Pages of the last report written.
  [[nodiscard]] int lastPageCount() const { return m_pages; }
  [[nodiscard]] QAction* action() const { return m_action; }

 private:
  void exportWithDialog();

  ProjectDocument* m_document;
  QMainWindow* m_window;
  SelectedBlows m_selectedBlows;
  QAction* m_action = nullptr;
  int m_pages = 0;
};

}  // namespace dm
