#pragma once
//! \file ResistanceEditor.h
//! "Fit by inspection" (issue 4 §5, thesis data set 12): a table and a bar chart of the soil elements,
//! edited by typing, dragging bars, keyboard nudges and moves of resistance, with undo and redo, and
//! the match quality, E1-E3 against their limits and R_o updated on every edit. Model effects (issue 6 §1)
//! are added and set in the EffectsPanel below the results, also as undo steps.

#include <Eigen/Core>
#include <QWidget>

#include "match/InspectionModel.h"
#include "units/Units.h"
#include "widgets/ResistanceTableModel.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTableView;
class QToolButton;

namespace dm {

class EffectsPanel;
class InspectionSession;
class ResistanceBarChart;

//! The resistance editor. All edits go through the session's QUndoStack; undoAction() and redoAction()
//! are meant for the application's Edit menu. Keys in the table: + / − change the current S0, quake or
//! damping cell by 5 %, with Ctrl by 1 % (Ctrl rather than Shift, because '+' itself needs Shift on many
//! keyboard layouts); consecutive nudges of one cell are one undo step. Elements are numbered 1..n from
//! the top as in the thesis; the API takes 0-based indices (index 8 is element 9).
class ResistanceEditor : public QWidget {
  Q_OBJECT

 public:
  //! An empty editor (no blow: nothing to edit).
  explicit ResistanceEditor(QWidget* parent = nullptr);
  ~ResistanceEditor() override;

  //! Starts fitting \p blow from \p soil (n elements, SI, S_p excluded) with precompression S_p. Clears
  //! undo history and locks. Throws std::invalid_argument (editor unchanged) for an unusable blow or soil.
  void setBlow(const BlowSignals& blow, const SoilParameters& soil, double precompression_N,
               const InspectionModelParams& params = {});
  //! True once a blow is set.
  [[nodiscard]] bool hasBlow() const;

  //! Shows the table, chart and results in SI (kN, mm, kN·s/m, m) or US customary (kip, in, kip·s/ft, ft).
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! Shows damping as d, Smith J or d·c/EA.
  void setDampingDisplay(DampingDisplay mode);

  //! The current soil (SI). Requires a blow (std::logic_error otherwise), as do the next four.
  [[nodiscard]] const SoilParameters& soil() const;
  //! Computed top force of the current soil on time(), N.
  [[nodiscard]] const Eigen::VectorXd& computedForce() const;
  //! The matching-window time grid, s, 0 at impact.
  [[nodiscard]] const Eigen::VectorXd& time() const;
  //! The model effects of the current fit (none after setBlow).
  [[nodiscard]] const ModelEffects& effects() const;
  //! MQ, E1-E3 and CR1-CR3 of the current soil and effects.
  [[nodiscard]] const MatchQuality& quality() const;
  //! R_o = S_o + S_p, N (A3.7).
  [[nodiscard]] double capacity() const;

  //! Moves \p amount_N of S0 from element \p from to element \p to (0-based) as one undo step; false
  //! (nothing changed) when refused, e.g. for a locked element (see InspectionSession::moveShear).
  bool moveShear(int from, int to, double amount_N);
  //! Changes the current table cell (S0, quake or damping) by \p fraction (0.05 = +5 %); false if the
  //! current cell holds no editable value.
  bool nudgeCurrent(double fraction);
  //! Makes element \p e (0-based) current in the table and outlines it in the chart.
  void selectElement(int e);

  [[nodiscard]] InspectionSession* session() const { return m_session; }
  [[nodiscard]] ResistanceTableModel* tableModel() const { return m_model; }
  [[nodiscard]] QTableView* tableView() const { return m_table; }
  [[nodiscard]] ResistanceBarChart* barChart() const { return m_chart; }
  [[nodiscard]] EffectsPanel* effectsPanel() const { return m_effects; }
  [[nodiscard]] QAction* undoAction() const { return m_undo; }  //!< Ctrl+Z, enabled when there is an edit
  [[nodiscard]] QAction* redoAction() const { return m_redo; }  //!< Ctrl+Shift+Z / Ctrl+Y
  //! The undo and redo buttons trigger \p undo and \p redo instead (a document's project-wide history,
  //! which records each edit of the editor); the editor's own actions lose their shortcuts, so that Ctrl+Z
  //! is not ambiguous. Its session still keeps its own history, for merging nudges.
  void useUndoActions(QAction* undo, QAction* redo);
  //! Shows or hides the editor's own Units box (hidden in the main window, where View \u2192 Units sets the
  //! units of every view at once).
  void setUnitsChoiceVisible(bool visible);
  //! The merge key of the last edit (-1: none or not mergeable), and its text.
  [[nodiscard]] int lastEditMergeKey() const;
  [[nodiscard]] QString lastEditText() const;

 Q_SIGNALS:
  //! The soil or the effects changed by an edit, an undo or a redo (not by setBlow); the model has been re-run.
  void solutionEdited();

 protected:
  //! Keyboard nudges on the table.
  bool eventFilter(QObject* object, QEvent* event) override;

 private:
  void fitColumns();
  QWidget* buildToolbar();
  QWidget* buildMovePanel();
  QWidget* buildQualityPanel();
  void refreshChart();
  void refreshResults();
  void refreshMoveUnits();
  void onMoveClicked();

  InspectionSession* m_session = nullptr;
  ResistanceTableModel* m_model = nullptr;
  QTableView* m_table = nullptr;
  ResistanceBarChart* m_chart = nullptr;
  EffectsPanel* m_effects = nullptr;
  QAction* m_undo = nullptr;
  QAction* m_redo = nullptr;
  QToolButton* m_undoButton = nullptr;
  QToolButton* m_redoButton = nullptr;
  QComboBox* m_unitsBox = nullptr;
  QLabel* m_unitsLabel = nullptr;
  QComboBox* m_dampingBox = nullptr;
  QSpinBox* m_moveFrom = nullptr;
  QSpinBox* m_moveTo = nullptr;
  QDoubleSpinBox* m_moveAmount = nullptr;
  QLabel* m_moveStatus = nullptr;
  QLabel* m_quality = nullptr;
  QLabel* m_e[3] = {nullptr, nullptr, nullptr};
  QLabel* m_capacity = nullptr;
  QLabel* m_shear = nullptr;
  QLabel* m_modelEffects = nullptr;
  units::System m_system = units::System::SI;
};

}  // namespace dm
