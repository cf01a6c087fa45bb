#pragma once
//! \file InspectionSession.h
//! The editable state of "fit by inspection" (issue 4 §5): an InspectionModel, the lock flags per soil
//! element and the QUndoStack through which every edit goes (table, bar drag, nudge, move resistance,
//! model effects).

#include <memory>

#include <QObject>
#include <QString>
#include <QVector>

#include "match/InspectionModel.h"

class QUndoStack;

namespace dm {

//! One editable value of a soil element.
enum class ResistanceField { Ultimate = 0, Quake = 1, Damping = 2 };

//! Holds the blow being fitted and pushes every change of its SoilParameters as an EditResistanceCommand,
//! so that undo restores the previous values bit for bit. Element indices are 0-based (index 0 is thesis
//! element 1, the top); SI throughout. Edits that would be invalid (negative values, out-of-range
//! elements, locked elements for drags and moves) are refused: they return false and change nothing.
class InspectionSession : public QObject {
  Q_OBJECT

 public:
  //! An empty session (no blow).
  explicit InspectionSession(QObject* parent = nullptr);
  ~InspectionSession() override;

  //! Starts a new fit: builds the forward model of \p blow, analyses \p soil, clears the undo history and
  //! the locks. Throws std::invalid_argument (session unchanged) when the model cannot be built.
  void setBlow(const BlowSignals& blow, const SoilParameters& soil, double precompression_N,
               const InspectionModelParams& params = {});
  //! True once setBlow() succeeded.
  [[nodiscard]] bool hasBlow() const { return m_model != nullptr; }
  //! The model; throws std::logic_error when there is no blow.
  [[nodiscard]] const InspectionModel& model() const;
  //! Number of soil elements, 0 without a blow.
  [[nodiscard]] int elements() const { return m_model ? m_model->elements() : 0; }
  //! The current soil; throws std::logic_error when there is no blow.
  [[nodiscard]] const SoilParameters& soil() const { return model().soil(); }
  //! The model effects of the current fit (empty without a blow or effects).
  [[nodiscard]] const ModelEffects& effects() const;
  //! The undo stack of the edits (owned by the session).
  [[nodiscard]] QUndoStack* undoStack() const { return m_stack; }

  //! Whether element \p e is locked against bar drags and moves of resistance (false when out of range).
  [[nodiscard]] bool isLocked(int e) const;
  //! Locks or unlocks element \p e (a view state, not an undoable edit). Throws std::out_of_range.
  void setLocked(int e, bool locked);
  //! All lock flags, one per element.
  [[nodiscard]] const QVector<bool>& locks() const { return m_locks; }

  //! Sets one value of element \p e (SI) as one undo step (table edits). Locks do not apply: the engineer
  //! typed the value for that very element.
  bool setValue(int e, ResistanceField field, double value_SI);
  //! Multiplies one value of element \p e by (1 + \p fraction). Consecutive nudges of the same cell merge
  //! into one undo step.
  bool nudge(int e, ResistanceField field, double fraction);
  //! S0 of element \p e from a bar drag (one undo step); refused for a locked element.
  bool dragUltimate(int e, double ultimate_N);
  //! Moves \p amount_N of static resistance S0 from element \p from to element \p to (data set 12); S_o is
  //! kept and it is one undo step. Refused when either element is locked, from == to, amount <= 0 or
  //! amount > S0(from). The receiving element keeps its quake and damping (a zero quake takes \p from's).
  bool moveShear(int from, int to, double amount_N);
  //! Replaces the whole soil as one undo step titled \p text; \p mergeKey >= 0 makes consecutive edits
  //! with the same key merge (see EditResistanceCommand). Refused when \p soil is invalid or unchanged.
  bool applySoil(const SoilParameters& soil, const QString& text, int mergeKey = -1);

  //! Replaces the model effects as one undo step titled \p text (EditEffectsCommand); \p mergeKey >= 0
  //! merges consecutive changes of one parameter. Refused (false) without a blow, when an effect is
  //! invalid for this pile (wrong count, value outside its bounds) or when nothing changes.
  bool applyEffects(const ModelEffects& effects, const QString& text, int mergeKey = -1);

  //! Sets the soil without touching the undo stack and re-runs the model; EditResistanceCommand's
  //! redo()/undo() call this. Throws std::invalid_argument for invalid soil, std::logic_error without blow.
  void restore(const SoilParameters& soil);
  //! Sets the effects without touching the undo stack and re-runs the model (EditEffectsCommand's
  //! redo()/undo()). Throws std::invalid_argument for invalid effects, std::logic_error without blow.
  void restoreEffects(const ModelEffects& effects);

 Q_SIGNALS:
  //! A new blow was set (element count, depths and measured force may all have changed).
  void blowChanged();
  //! The soil changed by an edit, an undo or a redo; the model has been re-run.
  void solutionChanged();
  //! The effects changed by an edit, an undo or a redo (solutionChanged() follows).
  void effectsChanged();
  //! Element \p e was locked or unlocked.
  void lockChanged(int e);

 private:
  [[nodiscard]] bool validElement(int e) const { return m_model && e >= 0 && e < m_model->elements(); }

  std::unique_ptr<InspectionModel> m_model;
  QVector<bool> m_locks;
  QUndoStack* m_stack = nullptr;
};

}  // namespace dm
