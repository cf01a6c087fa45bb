#include "record/CsvImport.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "record/CsvTokenizer.h"
#include "record/LineReader.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
#include "record/TextFileCheck.h"

namespace dm {

namespace {

const char* roleName(ColumnRole r) {
  switch (r) {
    case ColumnRole::Ignore:
      return "ignore";
    case ColumnRole::Time:
      return "time";
    case ColumnRole::Force:
      return "force";
    case ColumnRole::Acceleration:
      return "acceleration";
    case ColumnRole::Velocity:
      return "velocity";
  }
  return "?";
}

//! SI factor of \p unit for \p role; throws std::invalid_argument naming the accepted units.
double unitFactor(ColumnRole role, const std::string& unit) {
  static const std::map<ColumnRole, std::map<std::string, double>> table = {
      {ColumnRole::Time, {{"s", 1.0}, {"ms", units::ms}}},
      {ColumnRole::Force,
       {{"N", 1.0}, {"kN", units::kN}, {"kip", units::kip}, {"lbf", units::kip * 1.0e-3}}},  // 1 kip = 1000 lbf
      {ColumnRole::Acceleration, {{"mps2", 1.0}, {"g", units::g}, {"ftps2", units::ft}}},
      {ColumnRole::Velocity, {{"mps", 1.0}, {"ftps", units::ft}}},
  };
  const auto& units = table.at(role);
  if (const auto it = units.find(unit); it != units.end()) return it->second;
  std::string expected;
  for (const auto& [name, factor] : units) expected += (expected.empty() ? "" : "|") + name;
  throw std::invalid_argument("unknown " + std::string(roleName(role)) + " unit '" + unit + "' (expected " + expected +
                              ")");
}

bool isUsUnit(const std::string& unit) { return unit == "kip" || unit == "lbf" || unit == "ftps" || unit == "ftps2"; }

//! The text layout of \p spec (delimiter, decimal separator, skipped lines); throws std::invalid_argument.
void checkLayout(const CsvImportSpec& spec) {
  const char d = spec.delimiter;
  if (d != ',' && d != ';' && d != '\t' && d != ' ')
    throw std::invalid_argument("delimiter must be ',', ';', tab or ' ' (any run of blanks)");
  if (spec.decimalSeparator != '.' && spec.decimalSeparator != ',')
    throw std::invalid_argument("decimal separator must be '.' or ','");
  if (spec.decimalSeparator == d) throw std::invalid_argument("decimal separator and delimiter must differ");
  if (spec.skipLines < 0) throw std::invalid_argument("skip lines must be >= 0");
}

struct Target {
  const ColumnMapping* map;
  double factor;
};

//! The mapped columns of a file in SI, as importCsv and readMappedColumns read them.
struct ColumnData {
  std::vector<Target> targets;              //!< the non-ignored mappings, in spec order
  std::vector<std::vector<double>> values;  //!< per target
  long rows = 0;
  int timeTarget = -1;
  bool us = false;
};

//! Reads the mapped columns (the layout and units must be valid): all rows up to RecordLimits::maxSamples (more
//! is an error), or only the first \p previewRows.
ColumnData readColumns(std::istream& in, const std::string& sourceName, const CsvImportSpec& spec,
                       std::optional<long> previewRows);

}  // namespace

void CsvImportSpec::validate() const {
  checkLayout(*this);
  std::set<int> used;
  int nTime = 0, nForce = 0, nAccel = 0, nVel = 0;
  for (const ColumnMapping& c : columns) {
    if (c.role == ColumnRole::Ignore) continue;
    if (c.column < 0) throw std::invalid_argument("column index must be >= 0, got " + std::to_string(c.column));
    if (!used.insert(c.column).second)
      throw std::invalid_argument("column " + std::to_string(c.column + 1) + " is mapped twice");
    if (!std::isfinite(c.scale) || c.scale == 0.0)
      throw std::invalid_argument("scale of column " + std::to_string(c.column + 1) + " must be finite and non-zero");
    unitFactor(c.role, c.unit);
    nTime += c.role == ColumnRole::Time;
    nForce += c.role == ColumnRole::Force;
    nAccel += c.role == ColumnRole::Acceleration;
    nVel += c.role == ColumnRole::Velocity;
  }
  if (nTime > 1) throw std::invalid_argument("more than one time column mapped");
  if (nForce < 1 || nForce > 4) throw std::invalid_argument("map 1 to 4 force columns, got " + std::to_string(nForce));
  if (nAccel > 0 && nVel > 0)
    throw std::invalid_argument("acceleration and velocity columns mixed; map one motion kind");
  if (nAccel + nVel < 1 || nAccel + nVel > 4)
    throw std::invalid_argument("map 1 to 4 motion columns, got " + std::to_string(nAccel + nVel));
  if (nTime == 0 && (!samplingRate_Hz || !std::isfinite(*samplingRate_Hz) || !(*samplingRate_Hz > 0.0)))
    throw std::invalid_argument("no time column mapped: a positive sampling rate is needed");
  if (pile.empty()) throw std::invalid_argument("the import needs a pile model");
}

Record importCsv(const std::string& path, const CsvImportSpec& spec) {
  checkTextFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open file");
  return importCsv(in, path, spec);
}

Record importCsv(std::istream& in, const std::string& sourceName, const CsvImportSpec& spec) {
  spec.validate();
  const ColumnData data = readColumns(in, sourceName, spec, std::nullopt);
  const long rows = data.rows;
  if (rows < 3) throw RecordError(sourceName, 0, "fewer than 3 samples (got " + std::to_string(rows) + ")");

  Record rec;
  rec.name = spec.name;
  rec.blow = spec.blow;
  rec.pile = spec.pile;
  rec.sourceUnits = data.us ? units::System::US : units::System::SI;
  const auto toVector = [](const std::vector<double>& v) {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  if (data.timeTarget >= 0) {
    rec.time_s = toVector(data.values[static_cast<size_t>(data.timeTarget)]);
  } else {
    rec.time_s = Eigen::VectorXd::LinSpaced(rows, 0.0, static_cast<double>(rows - 1) / *spec.samplingRate_Hz);
  }
  for (size_t k = 0; k < data.targets.size(); ++k) {
    const ColumnRole role = data.targets[k].map->role;
    if (role == ColumnRole::Force) rec.force_N.push_back(toVector(data.values[k]));
    if (role == ColumnRole::Acceleration || role == ColumnRole::Velocity) {
      rec.motion.push_back(toVector(data.values[k]));
      rec.motionKind = role == ColumnRole::Velocity ? MotionKind::Velocity : MotionKind::Acceleration;
    }
  }
  return rec;
}

std::vector<Eigen::VectorXd> readMappedColumns(const std::string& path, const CsvImportSpec& spec, long maxRows) {
  checkTextFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open file");
  checkLayout(spec);
  const ColumnData data = readColumns(in, path, spec, maxRows);
  std::vector<Eigen::VectorXd> columns(spec.columns.size());
  for (size_t k = 0, t = 0; k < spec.columns.size(); ++k) {
    if (spec.columns[k].role == ColumnRole::Ignore) continue;
    const std::vector<double>& v = data.values[t++];
    columns[k] = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  return columns;
}

namespace {

ColumnData readColumns(std::istream& in, const std::string& sourceName, const CsvImportSpec& spec,
                       std::optional<long> previewRows) {
  const RecordLimits limits;
  LineReader reader(in, sourceName, limits.maxLineLength);
  CsvTokenizer tokenizer(spec.delimiter);

  ColumnData data;
  auto& targets = data.targets;
  int maxColumn = 0;
  for (const ColumnMapping& c : spec.columns) {
    if (c.role == ColumnRole::Ignore) continue;
    targets.push_back({&c, c.scale * unitFactor(c.role, c.unit)});
    maxColumn = std::max(maxColumn, c.column);
    data.us = data.us || isUsUnit(c.unit);
  }

  std::string raw;
  std::vector<std::string> cells;
  for (int i = 0; i < spec.skipLines; ++i) {
    if (!reader.next(raw))
      throw RecordError(sourceName, 0, "file ends within the " + std::to_string(spec.skipLines) + " skipped lines");
  }
  std::vector<std::string> header;
  if (spec.hasHeaderRow) {
    if (!reader.next(raw)) throw RecordError(sourceName, 0, "file ends before the header row");
    if (!tokenizer.split(raw, header)) throw RecordError(sourceName, reader.lineNumber(), "malformed header row");
  }
  const auto columnName = [&](int col) {
    const auto i = static_cast<size_t>(col);
    return i < header.size() && !header[i].empty() ? "'" + header[i] + "'" : std::to_string(col + 1);
  };

  auto& values = data.values;
  values.resize(targets.size());
  long& rows = data.rows;
  int& timeTarget = data.timeTarget;
  for (size_t k = 0; k < targets.size(); ++k)
    if (targets[k].map->role == ColumnRole::Time) timeTarget = static_cast<int>(k);
  int previousLine = 0;
  while (reader.next(raw)) {
    const int line = reader.lineNumber();
    if (CsvTokenizer::trim(raw).empty()) continue;
    if (previewRows && rows >= *previewRows) break;
    if (rows >= limits.maxSamples)
      throw RecordError(sourceName, line, "more than " + std::to_string(limits.maxSamples) + " samples");
    if (!tokenizer.split(raw, cells)) throw RecordError(sourceName, line, "malformed row (unbalanced quotes)");
    if (static_cast<int>(cells.size()) <= maxColumn) {
      throw RecordError(sourceName, line,
                        "ragged row: " + std::to_string(cells.size()) + " fields, the mapping uses column " +
                            std::to_string(maxColumn + 1));
    }
    for (size_t k = 0; k < targets.size(); ++k) {
      const int col = targets[k].map->column;
      const std::string& cell = cells[static_cast<size_t>(col)];
      const auto v = CsvTokenizer::parseNumber(cell, spec.decimalSeparator);
      if (!v) throw RecordError(sourceName, line, "non-numeric value '" + cell + "' in column " + columnName(col));
      if (!std::isfinite(*v))
        throw RecordError(sourceName, line, "non-finite value '" + cell + "' in column " + columnName(col));
      values[k].push_back(*v * targets[k].factor);
    }
    if (timeTarget >= 0) {
      const auto& t = values[static_cast<size_t>(timeTarget)];
      if (t.size() > 1 && !(t[t.size() - 1] > t[t.size() - 2])) {
        throw RecordError(sourceName, line,
                          "time not increasing in column " +
                              columnName(targets[static_cast<size_t>(timeTarget)].map->column) +
                              " after the row on line " + std::to_string(previousLine));
      }
    }
    previousLine = line;
    ++rows;
  }
  return data;
}

}  // namespace

std::vector<std::vector<std::string>> previewCsv(const std::string& path, char delimiter, int maxLines) {
  checkTextFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open file");
  LineReader reader(in, path, RecordLimits{}.maxLineLength);
  CsvTokenizer tokenizer(delimiter);
  std::vector<std::vector<std::string>> table;
  std::string raw;
  while (static_cast<int>(table.size()) < maxLines && reader.next(raw)) {
    std::vector<std::string> cells;
    if (!tokenizer.split(raw, cells))
      throw RecordError(path, reader.lineNumber(), "malformed line (unbalanced quotes)");
    table.push_back(std::move(cells));
  }
  return table;
}

}  // namespace dm
