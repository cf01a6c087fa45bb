#include "drive/DrivingLogReader.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "record/CsvTokenizer.h"
#include "record/LineReader.h"
#include "record/RecordError.h"
#include "units/Units.h"

namespace dm {

namespace {

//! One recognised column: where it is and the factor to SI.
struct LogColumn {
  int index = -1;
  double factor = 1.0;
  std::string name;
};

//! Takes \p cell when it is one of \p names (factor \p factors[k]); a second column of the same quantity
//! is an error, since which one to believe is not ours to guess.
bool takeColumn(const std::string& cell, int index, const std::vector<std::string>& names,
                const std::vector<double>& factors, LogColumn& column, const std::string& src, int line) {
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (cell != names[k]) continue;
    if (column.index >= 0)
      throw RecordError(src, line, "two columns for the same quantity: '" + column.name + "' and '" + cell + "'");
    column = {index, factors[k], cell};
    return true;
  }
  return false;
}

double logValue(const std::vector<std::string>& cells, const LogColumn& column, const std::string& src, int line) {
  const std::string& cell = cells[static_cast<std::size_t>(column.index)];
  const std::optional<double> v = CsvTokenizer::parseNumber(cell);
  if (!v) throw RecordError(src, line, "'" + cell + "' in column '" + column.name + "' is not a number");
  if (!std::isfinite(*v)) throw RecordError(src, line, "'" + cell + "' in column '" + column.name + "' is not finite");
  return *v * column.factor;
}

}  // namespace

DrivingLog DrivingLogReader::readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open the driving log");
  return read(in, path);
}

DrivingLog DrivingLogReader::read(std::istream& in, const std::string& src) {
  LineReader reader(in, src, kMaxLineLength);
  CsvTokenizer tokenizer(',');
  std::vector<std::string> cells;
  std::string raw;
  bool haveHeader = false;
  while (reader.next(raw)) {
    const std::string_view text = CsvTokenizer::trim(raw);
    if (text.empty() || text.front() == '#') continue;
    haveHeader = true;
    break;
  }
  if (!haveHeader) throw RecordError(src, 0, "empty driving log (expected a header such as depth_m,blows_per_0.25m)");
  const int headerLine = reader.lineNumber();
  if (!tokenizer.split(raw, cells)) throw RecordError(src, headerLine, "malformed header line");
  if (cells.size() == 1 && cells.front().find(';') != std::string::npos)
    throw RecordError(src, headerLine, "the header uses ';' between columns; a driving log uses ','");
  LogColumn depth, blows, stroke;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const int index = static_cast<int>(c);
    if (takeColumn(cells[c], index, {"depth_m", "depth_ft"}, {1.0, units::ft}, depth, src, headerLine)) continue;
    // Per ft to per 0.25 m: a count over 1 ft is a count over 0.25 m / 0.3048 m of it.
    if (takeColumn(cells[c], index, {"blows_per_0.25m", "blows_per_ft"}, {1.0, 0.25 / units::ft}, blows, src,
                   headerLine))
      continue;
    takeColumn(cells[c], index, {"stroke_m", "stroke_ft"}, {1.0, units::ft}, stroke, src, headerLine);
  }
  if (depth.index < 0) throw RecordError(src, headerLine, "missing depth column (depth_m or depth_ft)");
  if (blows.index < 0)
    throw RecordError(src, headerLine, "missing blow count column (blows_per_0.25m or blows_per_ft)");
  const double firstIncrement_m = blows.name == "blows_per_ft" ? units::ft : 0.25;

  std::vector<DrivingLogRow> rows;
  const std::size_t columns = cells.size();
  while (reader.next(raw)) {
    const int line = reader.lineNumber();
    const std::string_view text = CsvTokenizer::trim(raw);
    if (text.empty() || text.front() == '#') continue;
    if (!tokenizer.split(raw, cells)) throw RecordError(src, line, "malformed CSV row");
    if (cells.size() != columns)
      throw RecordError(
          src, line, "row has " + std::to_string(cells.size()) + " cells, the header has " + std::to_string(columns));
    DrivingLogRow r;
    r.depth_m = logValue(cells, depth, src, line);
    r.blowsPer025m = logValue(cells, blows, src, line);
    if (stroke.index >= 0) r.stroke_m = logValue(cells, stroke, src, line);
    if (r.blowsPer025m < 0.0) throw RecordError(src, line, "the blow count is negative");
    if (r.stroke_m && *r.stroke_m <= 0.0) throw RecordError(src, line, "the stroke must be > 0");
    r.fromDepth_m = rows.empty() ? r.depth_m - firstIncrement_m : rows.back().depth_m;
    if (!rows.empty() && r.depth_m <= rows.back().depth_m)
      throw RecordError(
          src, line,
          "the depth does not increase (" + cells[static_cast<std::size_t>(depth.index)] + " after the row before)");
    rows.push_back(r);
    if (static_cast<long>(rows.size()) > kMaxRows)
      throw RecordError(src, line, "more than " + std::to_string(kMaxRows) + " rows");
  }
  if (rows.empty()) throw RecordError(src, headerLine, "the driving log has no rows");
  try {
    return DrivingLog(std::move(rows));
  } catch (const std::invalid_argument& e) {
    throw RecordError(src, 0, e.what());
  }
}

}  // namespace dm
