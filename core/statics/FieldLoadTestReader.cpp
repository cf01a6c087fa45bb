#include "statics/FieldLoadTestReader.h"

#include "record/MetadataBlock.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <vector>

#include "record/CsvTokenizer.h"
#include "record/LineReader.h"
#include "record/RecordError.h"
#include "units/Units.h"

namespace dm {

namespace {

constexpr const char* kMagic = "# deltamatch-loadtest";

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

struct UnitDef {
  const char* unit;
  double factor;
  bool us;
};

struct ColumnPick {
  int index = -1;
  double factor = 1.0;
  bool us = false;
  std::string name;
};

// Matches "<prefix>_<unit>" against the allowed units; returns false if the prefix differs.
bool pickColumn(const std::string& cell, int index, const std::string& prefix, const std::vector<UnitDef>& allowed,
                const char* expected, ColumnPick& pick, const std::string& src, int line) {
  if (cell.rfind(prefix + "_", 0) != 0) return false;
  const std::string unit = cell.substr(prefix.size() + 1);
  if (pick.index >= 0)
    throw RecordError(src, line, "duplicate " + prefix + " column '" + cell + "' (already have '" + pick.name + "')");
  for (const UnitDef& u : allowed) {
    if (unit == u.unit) {
      pick = ColumnPick{index, u.factor, u.us, cell};
      return true;
    }
  }
  throw RecordError(src, line, "unknown unit '" + unit + "' in column '" + cell + "' (expected " + expected + ")");
}

double cellValue(const std::vector<std::string>& cells, const ColumnPick& col, const std::string& src, int line) {
  const std::string& cell = cells[static_cast<std::size_t>(col.index)];
  const auto v = CsvTokenizer::parseNumber(cell);
  if (!v) throw RecordError(src, line, "non-numeric value '" + cell + "' in column '" + col.name + "'");
  if (!std::isfinite(*v))
    throw RecordError(src, line, "value '" + cell + "' in column '" + col.name + "' is not finite");
  return *v * col.factor;
}

}  // namespace

LoadTestCurve FieldLoadTestReader::readFile(const std::string& path) const {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open file");
  return read(in, path);
}

LoadTestCurve FieldLoadTestReader::read(std::istream& in, const std::string& src) const {
  LineReader reader(in, src, kMaxLineLength);
  std::string raw;
  if (!reader.next(raw)) throw RecordError(src, 0, "empty file");
  {
    const std::string first = trim(raw);
    if (first.rfind(kMagic, 0) != 0) throw RecordError(src, 1, "missing header line '# deltamatch-loadtest 1'");
    const std::string version = trim(first.substr(std::string(kMagic).size()));
    if (version != "1")
      throw RecordError(src, 1, "unsupported deltamatch-loadtest version '" + version + "' (expected 1)");
  }

  LoadTestCurve curve;
  const bool haveHeader =
      readMetadataBlock(reader, src, raw, [&](const std::string& key, const std::string& value, int) {
        if (key == "name")
          curve.name = value;
        else
          curve.extraMetadata.emplace_back(key, value);
      });
  if (!haveHeader)
    throw RecordError(src, reader.lineNumber(), "missing column header line (e.g. 'load_kN,displacement_mm')");

  const int headerLine = reader.lineNumber();
  CsvTokenizer tokenizer(',');
  std::vector<std::string> cells;
  if (!tokenizer.split(raw, cells)) throw RecordError(src, headerLine, "malformed column header line");
  // A spreadsheet export with ';' as the list separator: one cell holding the whole header.
  if (cells.size() == 1 && cells.front().find(';') != std::string::npos)
    throw RecordError(src, headerLine, "the column header uses ';' between columns; this format uses ','");
  static const std::vector<UnitDef> loadUnits = {
      {"kN", units::kN, false}, {"kip", units::kip, true}, {"N", 1.0, false}};
  static const std::vector<UnitDef> dispUnits = {{"mm", 1.0e-3, false}, {"in", units::inch, true}, {"m", 1.0, false}};
  ColumnPick load, disp;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const int idx = static_cast<int>(c);
    if (pickColumn(cells[c], idx, "load", loadUnits, "kN, kip or N", load, src, headerLine)) continue;
    pickColumn(cells[c], idx, "displacement", dispUnits, "mm, in or m", disp, src, headerLine);
  }
  if (load.index < 0) throw RecordError(src, headerLine, "missing load column (expected load_kN, load_kip or load_N)");
  if (disp.index < 0)
    throw RecordError(src, headerLine,
                      "missing displacement column (expected displacement_mm, displacement_in or displacement_m)");
  curve.sourceUnits = (load.us || disp.us) ? units::System::US : units::System::SI;

  const std::size_t headerCells = cells.size();
  std::vector<double> loads, disps;
  while (reader.next(raw)) {
    const int line = reader.lineNumber();
    const std::string text = trim(raw);
    if (text.empty() || text[0] == '#') continue;
    if (!tokenizer.split(raw, cells)) throw RecordError(src, line, "malformed CSV row");
    if (cells.size() != headerCells)
      throw RecordError(
          src, line,
          "row has " + std::to_string(cells.size()) + " cells, the header has " + std::to_string(headerCells));
    loads.push_back(cellValue(cells, load, src, line));
    disps.push_back(cellValue(cells, disp, src, line));
    if (static_cast<long>(loads.size()) > kMaxPoints)
      throw RecordError(src, line, "more than " + std::to_string(kMaxPoints) + " points");
  }
  if (loads.size() < 2) throw RecordError(src, 0, "fewer than 2 points (" + std::to_string(loads.size()) + " found)");
  curve.load_N = Eigen::Map<const Eigen::VectorXd>(loads.data(), static_cast<Eigen::Index>(loads.size()));
  curve.displacement_m = Eigen::Map<const Eigen::VectorXd>(disps.data(), static_cast<Eigen::Index>(disps.size()));
  return curve;
}

}  // namespace dm
