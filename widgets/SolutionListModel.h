#pragma once
//! \file SolutionListModel.h
//! The solutions of one blow as an editable table (issue §6): a compare tick, the name (editable; the
//! preferred one bold with a star), the method, R_o and MQ.

#include <string>
#include <vector>

#include <QAbstractTableModel>

#include "project/Project.h"
#include "units/Units.h"

namespace dm {

//! Holds a copy of the blow's solutions; every change of the list emits solutionsEdited(), ticking a
//! solution for comparison emits compareChanged().
class SolutionListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  //! Columns.
  enum Column { Compare, Name, Method, Capacity, Quality, ColumnCount };

  //! An empty model.
  explicit SolutionListModel(QObject* parent = nullptr);

  //! Replaces the solutions (no solutionsEdited()); clears the compare ticks.
  void setSolutions(std::vector<ProjectSolution> solutions);
  //! The solutions as edited.
  [[nodiscard]] const std::vector<ProjectSolution>& solutions() const { return m_solutions; }
  //! Unit system of R_o.
  void setUnitSystem(units::System system);

  //! Inserts a copy of \p row after it, named "by inspection N" (the first free N), method "inspection",
  //! not preferred. Returns the new row, or -1 for a bad row.
  int duplicate(int row);
  //! Renames \p row. False (nothing changes) for a bad row, an empty name or a name another solution has.
  bool rename(int row, const QString& name);
  //! Removes \p row. False for a bad row.
  bool remove(int row);
  //! Makes \p row the blow's only preferred solution. False for a bad row.
  bool setPreferred(int row);
  //! Appends \p solution (its name made unique: "automatic", "automatic 2", ...) and returns its row.
  //! It becomes preferred when no other solution is, or when both it and the preferred one are engine
  //! results (automatic or thesis routine) and it matches better (a smaller MQ): a better match does not
  //! stay behind an earlier one. A solution edited by inspection is never displaced.
  int append(ProjectSolution solution);
  //! Ticks or unticks \p row for the overlay comparison.
  void setCompared(int row, bool on);
  //! The ticked solutions, in list order.
  [[nodiscard]] std::vector<ProjectSolution> compared() const;
  //! \p base when no solution has that name, else "base 2", "base 3", ...
  [[nodiscard]] std::string uniqueName(const std::string& base) const;

  //! Rows: one per solution.
  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  //! Columns: see Column.
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  //! Text, check state (Compare), bold font (preferred), value in display units (UserRole).
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  //! Renames (Name, EditRole) and ticks (Compare, CheckStateRole).
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  //! Name is editable, Compare checkable.
  [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;
  //! Column titles with units.
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 Q_SIGNALS:
  //! The list changed (duplicate, rename, remove, preferred, append).
  void solutionsEdited();
  //! The set of ticked solutions changed.
  void compareChanged();

 private:
  [[nodiscard]] bool valid(int row) const { return row >= 0 && row < rowCount(); }

  std::vector<ProjectSolution> m_solutions;
  std::vector<bool> m_compared;
  units::System m_system = units::System::SI;
};

}  // namespace dm
