#pragma once
//! \file CandidateTableModel.h
//! The screened effects of a diagnosis, round by round, ranked as the engine ranked them.

#include <memory>
#include <vector>

#include <QAbstractTableModel>
#include <QString>

#include "diagnose/Diagnosis.h"
#include "units/Units.h"

namespace dm {

//! One row per candidate of every round (round 1 first), in the engine's order within a round (by score).
//! The candidate each round added to the model is marked: kChosenRole is true, the row is bold and tinted.
//! Parameters are shown in display units: times in ms, gaps in mm (in), depths in m (ft); capacity in kN (kip).
//! The tooltips add the effect's physics, the plausible range, the MQ after the refit and the round's share.
class CandidateTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  //! Columns.
  enum Column {
    kRound,        //!< 1-based round
    kEffect,       //!< catalogue name, e.g. "signal_lag"
    kParameters,   //!< fitted values with units
    kImprovement,  //!< % of the baseline gap (MQ) removed
    kScore,        //!< BIC gain over the round's model
    kSignificant,  //!< "added" (the round's choice), "yes" or "no"
    kCapacity,     //!< R_o of the refit
    kColumnCount
  };
  //! Roles beyond Qt's.
  enum Role {
    kChosenRole = Qt::UserRole + 1,  //!< bool: the effect this round added
    kRoundRole,                      //!< int: 1-based round
    kIndexRole                       //!< int: index in DiagnosisRound::candidates
  };

  //! An empty model.
  explicit CandidateTableModel(QObject* parent = nullptr);

  //! Shows the rounds of \p diagnosis (may be null: empty table).
  void setDiagnosis(std::shared_ptr<const Diagnosis> diagnosis);
  //! Shows parameters and capacity in SI or US units.
  void setUnitSystem(units::System system);
  //! The current unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }

  //! The candidate shown in \p row, or nullptr when out of range.
  [[nodiscard]] const CandidateResult* candidate(int row) const;
  //! 1-based round of \p row (0 when out of range).
  [[nodiscard]] int roundOf(int row) const;
  //! True when \p row is the effect its round added to the model.
  [[nodiscard]] bool isChosen(int row) const;

  //! "tau = 0.200 ms", "x = 12.0 m, ratio = 0.80", "(none)" for an effect without parameters.
  [[nodiscard]] static QString parameterText(const ModelEffect& effect, units::System system);
  //! "signal_lag (tau = 0.185 ms) + hardening (h = 0.120)" in display units; "none" when empty.
  [[nodiscard]] static QString effectsText(const ModelEffects& effects, units::System system);

  //! One row per candidate of every round.
  [[nodiscard]] int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  //! kColumnCount.
  [[nodiscard]] int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  //! Display text, the chosen row's font and tint, tooltips and the roles above.
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  //! Column titles (force unit in the capacity column) and their tooltips.
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

 private:
  struct Row {
    int round = 0;  //!< 0-based
    int index = 0;  //!< in the round's candidates
  };

  std::shared_ptr<const Diagnosis> m_diagnosis;
  std::vector<Row> m_rows;
  units::System m_system = units::System::SI;
};

}  // namespace dm
