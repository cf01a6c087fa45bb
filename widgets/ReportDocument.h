#pragma once
//! \file ReportDocument.h
//! The multi-page PDF report of one blow or of several blows, written with Qt's own printing
//! (QPdfWriter, QTextDocument) and the Qwt renderer, without dialogs.

#include <cstddef>
#include <vector>

#include <QString>

#include "report/BlowReportData.h"
#include "report/ProjectReportData.h"
#include "units/Units.h"

namespace dm {

//! Builds and renders the report: per blow a text part (title block, the data-quality table with the blow's
//! overall status, the standard PDA quantities, pile and record, conditioning,
//! method and settings, the result table with E1-E3, the per-element table, Phase and Case results and
//! the load-test correlation) and then the standard figures, two per page, drawn as vectors.
class ReportDocument {
 public:
  //! Outcome of renderPdf().
  enum class Status { Ok, NoBlows, WriteFailed };

  //! \p blows must stay alive while the document is used.
  explicit ReportDocument(std::vector<const BlowReportData*> blows, units::System system = units::System::SI);
  //! The project report of \p project (issue #20), which must stay alive while the document is used.
  explicit ReportDocument(const ProjectReportData& project, units::System system = units::System::SI);

  //! The text part as HTML (what the PDF shows before the figures).
  [[nodiscard]] QString html() const;
  //! Writes the PDF (A4, 300 dpi) atomically through QSaveFile. The figures that do not apply are
  //! listed in the text instead.
  Status renderPdf(const QString& path);
  //! The project report (needs the ProjectReportData constructor): one title block with the site data and
  //! the project notes, the summary table (one row per blow: solution, method, R_o, shaft, toe, MQ), the
  //! capacity-by-blow chart (and the regression with three blows that have R_d), then each blow's text and
  //! figures as the single-blow report has them. Atomic, as renderPdf().
  Status renderProjectPdf(const QString& path);
  //! The project report's first part (title block, notes, summary) as HTML; empty without a project.
  [[nodiscard]] QString projectPartHtml() const;
  //! The text of blow \p k (0-based in the report) as HTML: in a project report under its own heading.
  [[nodiscard]] QString blowPartHtml(std::size_t k) const;
  //! Pages of the last renderPdf() or renderProjectPdf(): text pages plus figure pages.
  [[nodiscard]] int pageCount() const { return m_pages; }
  //! Short English description of a status.
  [[nodiscard]] static QString statusText(Status status);

 private:
  std::vector<const BlowReportData*> m_blows;
  units::System m_system;
  const ProjectReportData* m_project = nullptr;  //!< set: a project report
  int m_pages = 0;
};

}  // namespace dm
