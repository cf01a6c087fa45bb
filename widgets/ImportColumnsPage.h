#pragma once
//! \file ImportColumnsPage.h
//! Import wizard page 2: a role, a unit and a scale factor per column, or a sampling rate, and a plot preview.

#include <vector>

#include <QString>
#include <QStringList>

#include "record/CsvImport.h"
#include "widgets/ImportPage.h"

class QLineEdit;
class QTableWidget;

namespace dm {

class ImportPlotPreview;

//! One row per column of the previewed file: name, first value, role, unit and scale factor.
//! Roles are those CsvImport supports: ignore, time, F1..F4 (force), A1..A4 (acceleration) or V1..V4
//! (velocity; not mixed with A). CsvImport numbers the channels of a kind in mapping order, so the spec is
//! written time first, then F1..F4, A1..A4, V1..V4, and channels must be numbered from 1 without gaps.
//! Units: time s, ms; force kN, N, kip, lbf; acceleration m/s², g, ft/s²; velocity m/s, ft/s. The scale
//! multiplies the file's value before the unit conversion (a calibration factor). Without a time column the
//! sampling rate gives the time axis. Below the table a plot preview (ImportPlotPreview) shows the mapped force
//! and motion columns of the previewed file in SI, redrawn whenever a role, unit, scale or the rate changes.
class ImportColumnsPage : public ImportPage {
  Q_OBJECT

 public:
  explicit ImportColumnsPage(QWidget* parent = nullptr);

  //! The role codes offered: "ignore", "time", "F1".."F4", "A1".."A4", "V1".."V4".
  [[nodiscard]] static QStringList roleCodes();
  //! The spec unit strings offered for \p role ("kN", "g", "mps2", ...); empty for ignore or unknown.
  [[nodiscard]] static QStringList unitsFor(const QString& role);

  //! Shows one row per column named \p names with \p firstValues; settings of existing columns are kept.
  void setColumns(const QStringList& names, const QStringList& firstValues);
  //! Number of column rows.
  [[nodiscard]] int columnCount() const;
  //! Sets column \p column (0-based): role code, unit (empty = the role's default) and scale. False if the
  //! column, role or unit is unknown.
  bool setColumn(int column, const QString& role, const QString& unit = QString(), double scale = 1.0);
  //! Role code of \p column ("ignore" outside the table).
  [[nodiscard]] QString role(int column) const;
  //! Unit of \p column as a spec unit string.
  [[nodiscard]] QString unit(int column) const;
  //! Sets the sampling rate field (Hz), used when no column is the time.
  void setSamplingRate(double hz);

  //! Writes the column mappings and sampling rate into \p spec. False with \p error set if a channel is
  //! mapped twice, channels have gaps, a scale or the sampling rate is not a number.
  bool applyTo(CsvImportSpec& spec, QString* error) const;
  //! Shows the column mappings and sampling rate of \p spec (adds rows for columns beyond the preview).
  void load(const CsvImportSpec& spec);

  //! The file and text layout the plot preview reads (empty file: no preview).
  void setPreviewSource(const QString& file, const CsvImportSpec& layout);
  //! The plot preview.
  [[nodiscard]] ImportPlotPreview* plotPreview() const { return m_plot; }

 private:
  struct Row {
    QString role = QStringLiteral("ignore");
    QString unit;
    QString scale = QStringLiteral("1");
  };
  [[nodiscard]] Row rowState(int row) const;
  void rebuild(const QStringList& names, const QStringList& firstValues, const std::vector<Row>& rows);
  void setRowRole(int row, const QString& role, const QString& unit);
  void updateSamplingRateEnabled();
  void refreshPlot();

  QTableWidget* m_table;
  QLineEdit* m_samplingRate;
  ImportPlotPreview* m_plot;
  QString m_previewFile;
  CsvImportSpec m_previewLayout;
  bool m_rebuilding = false;  //!< no plot refresh per row while the table is rebuilt
};

}  // namespace dm
