#pragma once
//! \file MatchSnapshot.h
//! One live snapshot of a running match, as MatchRunner hands it from the worker to the GUI thread.

#include <memory>
#include <variant>

#include <QMetaType>

#include "match/Optimizer.h"
#include "match/ThesisRoutine.h"

namespace dm {

//! A copy of what the engine posted: a ThesisSnapshot (Progress::thesisSnapshot) after every lumped-mass
//! analysis of the thesis routine, or an OptimizerSnapshot (Progress::optimizerSnapshot) after every accepted
//! optimizer step.
struct MatchSnapshot {
  int sequence = 0;  //!< 1-based number of the snapshot within its run (the analysis number)
  std::variant<ThesisSnapshot, OptimizerSnapshot> data;  //!< what the engine posted

  //! The thesis routine's snapshot, or nullptr.
  [[nodiscard]] const ThesisSnapshot* thesis() const { return std::get_if<ThesisSnapshot>(&data); }
  //! The optimizer's snapshot, or nullptr.
  [[nodiscard]] const OptimizerSnapshot* optimizer() const { return std::get_if<OptimizerSnapshot>(&data); }
};

//! Snapshots are shared read-only between the runner and every view that shows them.
using MatchSnapshotPtr = std::shared_ptr<const MatchSnapshot>;

}  // namespace dm

Q_DECLARE_METATYPE(dm::MatchSnapshotPtr)
