#pragma once
//! \file BlowListModel.h
//! The blows of a project as a table: blow id, capacity R_o, max D and MQ of each blow's preferred
//! solution, in SI or US customary units; the blows of a site's event also have their depth.

#include <optional>
#include <vector>

#include <QAbstractTableModel>
#include <QString>

#include "project/Project.h"
#include "quality/QualityStatus.h"
#include "site/SiteBlowSummary.h"
#include "units/Units.h"

namespace dm {

//! What the navigator and the capacity-by-blow chart show of one blow (SI).
struct BlowSummary {
  QString id;                          //!< the record's blow id (or its name when it has none)
  std::optional<double> capacity_N;    //!< R_o of the preferred solution (none: no preferred solution)
  std::optional<double> rangeLow_N;    //!< capacity range of the preferred solution
  std::optional<double> rangeHigh_N;   //!< capacity range of the preferred solution
  std::optional<double> maxDamping_N;  //!< max D of the preferred solution
  std::optional<double> quality;       //!< MQ of the preferred solution
  int solutions = 0;                   //!< number of solutions of the blow
  //! Data-quality status of the blow (QualityScreen with its conditioning); none when it was not screened.
  std::optional<QualityStatus> dataQuality;
  QString dataQualityText;        //!< "fail (clipping A1, A2)"
  std::optional<double> depth_m;  //!< penetration depth of a site's blow (a project's blows have none)

  //! The summary of \p blow; \p index (0-based) names blows without an id.
  static BlowSummary of(const ProjectBlow& blow, int index);
  //! The summary of a site's blow as listed (no record read: R_o and MQ of its stored result, its stored
  //! data quality, no max D).
  static BlowSummary of(const SiteBlowSummary& blow);
};

//! Read-only table model; Qt::DisplayRole gives formatted text, Qt::UserRole the value in display
//! units as a double (invalid when absent). A blow whose data quality warns or fails is marked in the Id
//! column (Qt::DecorationRole: an orange or red light; Qt::ToolTipRole: the flagged checks).
class BlowListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  //! Columns.
  enum Column { Id, Capacity, MaxDamping, Quality, Depth, ColumnCount };

  //! An empty model.
  explicit BlowListModel(QObject* parent = nullptr);

  //! Replaces the rows.
  void setBlows(std::vector<BlowSummary> blows);
  //! The rows.
  [[nodiscard]] const std::vector<BlowSummary>& blows() const { return m_blows; }
  //! Some row has a depth (the navigator shows the Depth column).
  [[nodiscard]] bool hasDepths() const { return m_hasDepths; }
  //! Some row has a max D (a site's listing has none: SiteBlowSummary carries R_o and MQ only).
  [[nodiscard]] bool hasMaxDamping() const { return m_hasMaxDamping; }
  //! Unit system of the force columns.
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }

  //! Rows: one per blow.
  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  //! Columns: see Column.
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  //! Text (DisplayRole), value in display units (UserRole), alignment.
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  //! Column titles with units ("R_o (kN)").
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<BlowSummary> m_blows;
  bool m_hasDepths = false;
  bool m_hasMaxDamping = false;
  units::System m_system = units::System::SI;
};

}  // namespace dm
