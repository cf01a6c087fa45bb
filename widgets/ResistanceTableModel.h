#pragma once
//! \file ResistanceTableModel.h
//! The soil elements of a fit by inspection as a table: depth, S0, quake, damping and a lock per element.

#include <optional>

#include <QAbstractTableModel>

#include "units/Units.h"
#include "widgets/InspectionSession.h"

namespace dm {

//! How the damping column shows (and reads) the damping of an element.
enum class DampingDisplay {
  Coefficient,   //!< d, kN·s/m or kip·s/ft
  SmithJ,        //!< J = d / S0, s/m or s/ft (empty where S0 = 0)
  Dimensionless  //!< d·c/EA, the thesis's form (Table 4.1), with EA/c at the gauges
};

//! One row per soil element, labelled 1..n from the top as in the thesis (row r is element index r). Values
//! are shown in the chosen unit system; Qt::EditRole gives and takes the unconverted display value (a
//! double), Qt::DisplayRole a rounded text, kSIRole the SI value. Edits are converted back to SI and go
//! through the session (one undo step each); the model itself never changes the soil.
class ResistanceTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { DepthColumn = 0, UltimateColumn, QuakeColumn, DampingColumn, LockColumn, ColumnCount };
  //! Role of the SI value of a cell (double; the lock column has none).
  static constexpr int kSIRole = Qt::UserRole + 1;

  //! A view of \p session (not owned; must outlive the model).
  explicit ResistanceTableModel(InspectionSession* session, QObject* parent = nullptr);

  [[nodiscard]] int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  //! Qt::EditRole: a value in display units for S0, quake, damping; Qt::CheckStateRole: the lock.
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;
  //! Column titles with their unit ("S₀ (kN)"); rows "1" … "n" (the toe is marked).
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

  //! Switches all columns between SI and US customary units.
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! Switches the damping column between d, Smith J and d·c/EA.
  void setDampingDisplay(DampingDisplay mode);
  [[nodiscard]] DampingDisplay dampingDisplay() const { return m_damping; }

  //! The unit label of \p column in the current system and mode ("kN", "s/ft", "" for d·c/EA).
  [[nodiscard]] QString unitLabel(int column) const;
  //! The field a column edits; empty for depth and lock.
  [[nodiscard]] static std::optional<ResistanceField> fieldOf(int column);
  //! The column showing \p field.
  [[nodiscard]] static int columnOf(ResistanceField field);

 private:
  //! SI value of one display unit of a value column (for d·c/EA: EA/c; for J: SI J per display J).
  [[nodiscard]] double factor(int column) const;
  //! SI value of cell (row, column), empty for J where S0 = 0.
  [[nodiscard]] std::optional<double> displayValue(int row, int column) const;
  void refreshValues();
  void refreshAll();

  InspectionSession* m_session;
  units::System m_system = units::System::SI;
  DampingDisplay m_damping = DampingDisplay::Coefficient;
};

}  // namespace dm
