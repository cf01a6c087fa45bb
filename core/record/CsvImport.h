#pragma once
//! \file CsvImport.h
//! Generic CSV/ASCII import: column mapping, units, scale factors, time column or sampling rate.
//! The GUI import wizard sits on this API.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "record/Record.h"

namespace dm {

//! Role of one column in a generic file.
enum class ColumnRole { Ignore, Time, Force, Acceleration, Velocity };

//! How one column maps into a Record.
struct ColumnMapping {
  int column = 0;  //!< 0-based column index
  ColumnRole role = ColumnRole::Ignore;
  std::string unit;    //!< time: s|ms; force: N|kN|kip|lbf; accel: mps2|g|ftps2; velocity: mps|ftps
  double scale = 1.0;  //!< multiplies the value before unit conversion (e.g. calibration)
};

//! A complete mapping; it can be saved and reused (see toJson/fromJson in the project module).
struct CsvImportSpec {
  char delimiter = ',';
  char decimalSeparator = '.';
  int skipLines = 0;         //!< lines skipped before the header/data
  bool hasHeaderRow = true;  //!< first non-skipped line holds column names
  std::vector<ColumnMapping> columns;
  std::optional<double> samplingRate_Hz;  //!< used when no Time column is mapped
  PileModel pile;
  std::string name;
  std::string blow;
  void validate() const;  //!< throws std::invalid_argument (no force, no motion, mixed motion kinds, ...)
};

//! Imports a generic delimited text file. Throws dm::RecordError (file, line, reason).
Record importCsv(const std::string& path, const CsvImportSpec& spec);
Record importCsv(std::istream& in, const std::string& sourceName, const CsvImportSpec& spec);

//! The mapped columns of \p path in SI (scale and unit applied), one per entry of spec.columns (empty for Ignore),
//! from the first \p maxRows data rows: the import wizard's plot preview. Unlike importCsv it needs neither a
//! pile nor a complete mapping. Throws dm::RecordError for the file, std::invalid_argument for the layout or a unit.
std::vector<Eigen::VectorXd> readMappedColumns(const std::string& path, const CsvImportSpec& spec, long maxRows);

//! First \p maxLines lines split into cells, for a preview table. Throws dm::RecordError if unreadable.
std::vector<std::vector<std::string>> previewCsv(const std::string& path, char delimiter, int maxLines = 50);

}  // namespace dm
