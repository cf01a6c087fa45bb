#pragma once
//! \file DoctorView.h
//! The discrepancy workflow ("doctor") of one blow: where the best match disagrees with the measurement,
//! which effects were screened, which one was added, and how much of the gap it closed.

#include <memory>
#include <vector>

#include <QString>
#include <QWidget>

#include "diagnose/Diagnoser.h"
#include "diagnose/Diagnosis.h"
#include "record/BlowSignals.h"
#include "units/Units.h"

class QLabel;
class QProgressBar;
class QSplitter;
class QTabWidget;
class QPushButton;
class QTableView;
class QTextBrowser;

namespace dm {

class CandidateTableModel;
class DiagnoseRunner;
class GapSummaryTable;
class PlotView;
class WindowZoneItem;

//! Two plots over a Diagnosis and its tables:
//! - overlay plot: measured force and the computed force of the base model and of the final model (with the
//!   chosen effects) against t in ms; curve ids "measured", "baseline", "final";
//! - residual plot: measured - computed before ("before") and after ("after"), with the noise threshold;
//! - both plots shade the disagreement windows (WindowZoneItem "W1", "W2", ... with their meaning);
//! - the ranked candidates of every round (CandidateTableModel, chosen rows highlighted), the gap before and
//!   after (GapSummaryTable) and the engine's explanation.
//! With a blow (setBlow) the Diagnose button runs dm::diagnose on a DiagnoseRunner (progress bar, Cancel) and
//! shows the result when it arrives. Forces in kN (SI) or kip (US); time in ms.
class DoctorView : public QWidget {
  Q_OBJECT

 public:
  //! An empty view (Diagnose disabled until setBlow()).
  explicit DoctorView(QWidget* parent = nullptr);
  ~DoctorView() override;

  //! The blow the Diagnose button diagnoses (copied). Clears a shown diagnosis, which belongs to another blow;
  //! a running diagnosis is cancelled.
  void setBlow(const BlowSignals& blow);
  //! True once setBlow() was called.
  [[nodiscard]] bool hasBlow() const { return m_hasBlow; }
  //! Options of the next diagnosis (validated by the engine when it starts).
  void setParams(const DiagnoseParams& params) { m_params = params; }
  //! The options of the next diagnosis.
  [[nodiscard]] const DiagnoseParams& params() const { return m_params; }

  //! Shows a finished (or cancelled) diagnosis; null clears the view.
  void setDiagnosis(std::shared_ptr<const Diagnosis> diagnosis);
  //! The diagnosis shown (null when none).
  [[nodiscard]] const std::shared_ptr<const Diagnosis>& diagnosis() const { return m_diagnosis; }
  //! Removes the diagnosis (the blow is kept).
  void clear();

  //! Starts diagnosing the blow (as the Diagnose button). Returns false without a blow or while running.
  bool startDiagnosis();
  //! Asks a running diagnosis to stop (as the Cancel button).
  void cancelDiagnosis();

  //! kN (SI) or kip (US) in the plots and tables; time stays in ms.
  void setUnitSystem(units::System system);
  //! The current unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }

  //! Measured, baseline and final computed force.
  [[nodiscard]] PlotView* overlayPlot() const { return m_overlay; }
  //! Measured - computed force before and after.
  [[nodiscard]] PlotView* residualPlot() const { return m_residual; }
  //! The window zones of \p plot (one of the two), in window order.
  [[nodiscard]] static std::vector<WindowZoneItem*> windowZones(const PlotView* plot);
  //! The ranked candidates.
  [[nodiscard]] QTableView* candidateView() const { return m_candidateView; }
  //! Their model.
  [[nodiscard]] CandidateTableModel* candidateModel() const { return m_candidates; }
  //! The gap before and after.
  [[nodiscard]] GapSummaryTable* summaryTable() const { return m_summary; }
  //! The explanation in words.
  [[nodiscard]] QTextBrowser* explanationBrowser() const { return m_explanation; }
  //! One line: the chosen effects and the gap reduction, or the run's state.
  [[nodiscard]] QLabel* headlineLabel() const { return m_headline; }
  //! Starts a diagnosis.
  [[nodiscard]] QPushButton* diagnoseButton() const { return m_diagnoseButton; }
  //! Cancels it.
  [[nodiscard]] QPushButton* cancelButton() const { return m_cancelButton; }
  //! Adopt as solution (adoptRequested), enabled for a completed diagnosis.
  [[nodiscard]] QPushButton* adoptButton() const { return m_adoptButton; }
  //! The run's progress (0..1000).
  [[nodiscard]] QProgressBar* progressBar() const { return m_progress; }
  //! The runner the buttons drive.
  [[nodiscard]] DiagnoseRunner* runner() const { return m_runner; }

 Q_SIGNALS:
  //! A diagnosis was shown (setDiagnosis or a run that finished).
  void diagnosisShown();
  //! Adopt as solution was pressed: \p diagnosis's final refit and chosen effects become a solution.
  void adoptRequested(const std::shared_ptr<const dm::Diagnosis>& diagnosis);

 public:
  //! Below this width the plots and the result are two tabs instead of side by side (issue #20: a 1366 px
  //! screen gives the docked view about 450 px).
  static constexpr int kSideBySideWidth_px = 1000;
  //! True when the plots and the result are side by side (wide), false when they are tabs (narrow).
  [[nodiscard]] bool isSideBySide() const { return m_sideBySide; }

  //! No height-for-width: with it (the headline's word wrap) the dock's scroll area asked for the view's whole
  //! preferred height and scrolled at 1366 x 768 (issue #20).
  [[nodiscard]] bool hasHeightForWidth() const override { return false; }
  [[nodiscard]] int heightForWidth(int /*width*/) const override { return -1; }  // QScrollArea asks the layout

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void arrange(bool sideBySide);
  void rebuildPlots();
  void updateHeadline();
  void updateButtons();
  void onFinished();

  QSplitter* m_main = nullptr;   //!< wide: plots | result
  QTabWidget* m_tabs = nullptr;  //!< narrow: a tab each
  QWidget* m_plots = nullptr;
  QWidget* m_side = nullptr;
  QSplitter* m_tables = nullptr;          //!< gap, candidates and (wide) explanation
  QWidget* m_candidatesGroup = nullptr;   //!< narrow: a tab of its own
  QWidget* m_explanationGroup = nullptr;  //!< narrow: a tab of its own
  bool m_sideBySide = true;
  PlotView* m_overlay = nullptr;
  PlotView* m_residual = nullptr;
  CandidateTableModel* m_candidates = nullptr;
  QTableView* m_candidateView = nullptr;
  GapSummaryTable* m_summary = nullptr;
  QTextBrowser* m_explanation = nullptr;
  QLabel* m_headline = nullptr;
  QPushButton* m_diagnoseButton = nullptr;
  QPushButton* m_cancelButton = nullptr;
  QPushButton* m_adoptButton = nullptr;
  QProgressBar* m_progress = nullptr;
  DiagnoseRunner* m_runner = nullptr;
  std::shared_ptr<const Diagnosis> m_diagnosis;
  BlowSignals m_blow;
  bool m_hasBlow = false;
  void showExplanation();
  DiagnoseParams m_params;
  QString m_runState;    //!< the run's state or outcome when it did not produce the shown diagnosis
  int m_blowSerial = 0;  //!< incremented by setBlow: a run started on an earlier blow is not shown
  int m_runSerial = -1;  //!< m_blowSerial when the current run started
  units::System m_system = units::System::SI;
};

}  // namespace dm
