#include "record/CsvAutodetection.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <utility>

#include "record/CsvTokenizer.h"
#include "record/LineReader.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
#include "record/TextFileCheck.h"

namespace dm {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

//! Header unit spellings (lower case, blanks removed) -> role kind and CsvImport unit string.
const std::map<std::string, std::pair<ColumnRole, std::string>>& unitSpellings() {
  using R = ColumnRole;
  static const std::map<std::string, std::pair<R, std::string>> t = {
      {"s", {R::Time, "s"}},
      {"sec", {R::Time, "s"}},
      {"ms", {R::Time, "ms"}},
      {"msec", {R::Time, "ms"}},
      {"n", {R::Force, "N"}},
      {"kn", {R::Force, "kN"}},
      {"kip", {R::Force, "kip"}},
      {"kips", {R::Force, "kip"}},
      {"lbf", {R::Force, "lbf"}},
      {"lb", {R::Force, "lbf"}},
      {"lbs", {R::Force, "lbf"}},
      {"g", {R::Acceleration, "g"}},
      {"m/s2", {R::Acceleration, "mps2"}},
      {"m/s^2", {R::Acceleration, "mps2"}},
      {"m/s\xC2\xB2", {R::Acceleration, "mps2"}},
      {"mps2", {R::Acceleration, "mps2"}},
      {"m/sec2", {R::Acceleration, "mps2"}},
      {"ms-2", {R::Acceleration, "mps2"}},
      {"ft/s2", {R::Acceleration, "ftps2"}},
      {"ft/s^2", {R::Acceleration, "ftps2"}},
      {"ft/s\xC2\xB2", {R::Acceleration, "ftps2"}},
      {"ftps2", {R::Acceleration, "ftps2"}},
      {"fps2", {R::Acceleration, "ftps2"}},
      {"ft/sec2", {R::Acceleration, "ftps2"}},
      {"m/s", {R::Velocity, "mps"}},
      {"mps", {R::Velocity, "mps"}},
      {"m/sec", {R::Velocity, "mps"}},
      {"ft/s", {R::Velocity, "ftps"}},
      {"ftps", {R::Velocity, "ftps"}},
      {"fps", {R::Velocity, "ftps"}},
      {"ft/sec", {R::Velocity, "ftps"}},
  };
  return t;
}

//! Column names (lower case) -> role.
const std::map<std::string, ColumnRole>& nameSpellings() {
  using R = ColumnRole;
  static const std::map<std::string, R> t = {
      {"t", R::Time},
      {"time", R::Time},
      {"f", R::Force},
      {"force", R::Force},
      {"frc", R::Force},
      {"a", R::Acceleration},
      {"acc", R::Acceleration},
      {"accel", R::Acceleration},
      {"acceleration", R::Acceleration},
      {"accn", R::Acceleration},
      {"v", R::Velocity},
      {"vel", R::Velocity},
      {"velocity", R::Velocity},
  };
  return t;
}

std::string withoutBlanks(std::string_view s) {
  std::string out;
  for (char c : s)
    if (c != ' ' && c != '\t') out.push_back(c);
  return out;
}

const char* kindName(ColumnRole r) {
  switch (r) {
    case ColumnRole::Time:
      return "time";
    case ColumnRole::Force:
      return "force";
    case ColumnRole::Acceleration:
      return "acceleration";
    case ColumnRole::Velocity:
      return "velocity";
    case ColumnRole::Ignore:
      break;
  }
  return "ignored";
}

const char* defaultUnit(ColumnRole r) {
  switch (r) {
    case ColumnRole::Force:
      return "kN";
    case ColumnRole::Acceleration:
      return "g";
    case ColumnRole::Velocity:
      return "mps";
    default:
      return "ms";
  }
}

//! "name [unit]" split into name and unit (unit empty when there is none).
std::pair<std::string, std::string> splitUnit(const std::string& cell) {
  static const std::regex bracket(R"(^(.*?)\s*[\[\(\{]\s*([^\]\)\}]*?)\s*[\]\)\}]\s*$)");
  static const std::regex suffix(R"(^(.*?)[\s_]+(\S+)$)");
  std::smatch m;
  if (std::regex_match(cell, m, bracket)) return {m[1].str(), m[2].str()};
  // 'acc1 m/s2' or 'force1_kN': the last word is the unit only if it is one ('acc 1' is a name).
  if (std::regex_match(cell, m, suffix) && unitSpellings().count(lower(withoutBlanks(m[2].str()))) > 0)
    return {m[1].str(), m[2].str()};
  return {cell, std::string()};
}

}  // namespace

ColumnGuess guessColumn(std::string_view headerCell) {
  ColumnGuess g;
  std::string cell(CsvTokenizer::trim(headerCell));
  while (!cell.empty() && (cell.front() == '#' || cell.front() == '"' || cell.front() == ' ')) cell.erase(0, 1);
  const auto [namePart, unitPart] = splitUnit(cell);
  static const std::regex namePattern(R"(^([a-z]+)[\s_.\-]*([0-9]*)$)");
  std::smatch m;
  const std::string name = lower(CsvTokenizer::trim(namePart));
  if (!std::regex_match(name, m, namePattern) || nameSpellings().count(m[1].str()) == 0) {
    g.why = "unknown column name";
    return g;
  }
  const ColumnRole role = nameSpellings().at(m[1].str());
  const std::string digits = m[2].str();
  const int channel = digits.empty() || digits.size() > 2 ? (digits.empty() ? 0 : 99) : std::stoi(digits);
  if (role == ColumnRole::Time && !digits.empty()) {
    g.why = "a numbered time column is ambiguous";
    return g;
  }
  if (role != ColumnRole::Time && (digits.size() > 0 && (channel < 1 || channel > 4))) {
    g.why = "channel " + digits + " is not 1 to 4";
    return g;
  }
  if (!unitPart.empty()) {
    const auto it = unitSpellings().find(lower(withoutBlanks(unitPart)));
    if (it == unitSpellings().end()) {
      g.why = "unit '" + unitPart + "' not recognized";
      return g;
    }
    if (it->second.first != role) {
      g.why = "unit '" + unitPart + "' is not a " + kindName(role) + " unit";
      return g;
    }
    g.unit = it->second.second;
  }
  g.role = role;
  g.channel = channel;
  return g;
}

namespace {

struct SampleLine {  // not "Line": unity builds join this file with others
  std::string text;
  bool blank = true;
};

struct Layout {
  char delimiter = ',';
  char decimal = '.';
  int dataStart = -1;  //!< index of the first data line in the sample
  int rows = 0;        //!< consecutive data lines from dataStart (blank lines not counted)
  int fields = 0;
};

//! Cells without trailing empty ones (a trailing delimiter), or nullopt if the line does not split.
std::optional<std::vector<std::string>> cellsOf(CsvTokenizer& tokenizer, const std::string& text) {
  std::vector<std::string> cells;
  if (!tokenizer.split(text, cells)) return std::nullopt;
  while (!cells.empty() && cells.back().empty()) cells.pop_back();
  return cells;
}

//! Number of numeric fields of \p text, 0 when a cell is not a number.
int numericFields(CsvTokenizer& tokenizer, const std::string& text, char decimal) {
  const auto cells = cellsOf(tokenizer, text);
  if (!cells || cells->empty()) return 0;
  for (const std::string& c : *cells)
    if (!CsvTokenizer::parseNumber(c, decimal)) return 0;
  return static_cast<int>(cells->size());
}

Layout layoutFor(const std::vector<SampleLine>& lines, char delimiter, char decimal) {
  CsvTokenizer tokenizer(delimiter);
  std::vector<int> fields(lines.size(), 0);
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (!lines[i].blank) fields[i] = numericFields(tokenizer, lines[i].text, decimal);
  Layout best{delimiter, decimal};
  // A data block: consecutive non-blank lines of the same number (>= 2) of numbers; the longest wins, and of
  // equal ones the first (a short block of numbers in the metadata is not the data).
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].blank || fields[i] < 2) continue;
    int rows = 0;
    std::size_t j = i;
    for (; j < lines.size(); ++j) {
      if (lines[j].blank) continue;
      if (fields[j] != fields[i]) break;
      ++rows;
    }
    if (rows > best.rows) best = {delimiter, decimal, static_cast<int>(i), rows, fields[i]};
    i = j == lines.size() ? j : j - 1;
  }
  return best;
}

//! The step of the time column in the sample (median of the positive differences), or 0.
double timeStep(const std::vector<SampleLine>& lines, const Layout& layout, int column) {
  CsvTokenizer tokenizer(layout.delimiter);
  std::vector<double> t;
  for (std::size_t i = static_cast<std::size_t>(layout.dataStart); i < lines.size(); ++i) {
    if (lines[i].blank) continue;
    const auto cells = cellsOf(tokenizer, lines[i].text);
    if (!cells || static_cast<int>(cells->size()) <= column) break;
    const auto v = CsvTokenizer::parseNumber((*cells)[static_cast<std::size_t>(column)], layout.decimal);
    if (!v) break;
    t.push_back(*v);
  }
  std::vector<double> steps;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] > t[k - 1]) steps.push_back(t[k] - t[k - 1]);
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

std::string delimiterName(char d) {
  switch (d) {
    case '\t':
      return "tab";
    case ';':
      return "semicolon";
    case ',':
      return "comma";
    default:
      return "blanks";
  }
}

}  // namespace

CsvAutodetection autodetectCsv(const std::string& path) {
  checkTextFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open file");
  return autodetectCsv(in, path);
}

CsvAutodetection autodetectCsv(std::istream& in, const std::string& sourceName) {
  LineReader reader(in, sourceName, RecordLimits{}.maxLineLength);
  std::vector<SampleLine> lines;
  std::string raw;
  while (static_cast<int>(lines.size()) < kAutodetectLines && reader.next(raw)) {
    const bool blank = CsvTokenizer::trim(raw).empty();
    lines.push_back({raw, blank});
  }
  if (lines.empty()) throw RecordError(sourceName, 0, "empty file");

  // Preference on equal evidence: tab, semicolon, comma, blanks; a decimal point before a decimal comma.
  Layout layout;
  for (const char d : {'\t', ';', ',', ' '})
    for (const char dec : {'.', ','}) {
      if (dec == d) continue;
      const Layout l = layoutFor(lines, d, dec);
      if (l.rows > layout.rows || (l.rows == layout.rows && l.rows > 0 && l.fields > layout.fields)) layout = l;
    }
  if (layout.rows == 0)
    throw RecordError(sourceName, 0,
                      "no rows of at least two numbers in the first " + std::to_string(lines.size()) +
                          " lines: the delimiter could not be detected");

  CsvAutodetection result;
  CsvImportSpec& spec = result.spec;
  spec.delimiter = layout.delimiter;
  spec.decimalSeparator = layout.decimal;
  spec.hasHeaderRow = false;
  spec.skipLines = layout.dataStart;
  // The header is the last non-blank line above the data, if it has one cell per column.
  int headerLine = layout.dataStart - 1;
  while (headerLine >= 0 && lines[static_cast<std::size_t>(headerLine)].blank) --headerLine;
  CsvTokenizer tokenizer(layout.delimiter);
  if (headerLine >= 0) {
    const auto cells = cellsOf(tokenizer, lines[static_cast<std::size_t>(headerLine)].text);
    if (cells && static_cast<int>(cells->size()) == layout.fields) {
      spec.hasHeaderRow = true;
      spec.skipLines = headerLine;
      result.header = *cells;
    }
  }
  result.notes.push_back(
      delimiterName(layout.delimiter) + " delimiter, decimal " + (layout.decimal == ',' ? "comma" : "point") + ", " +
      std::to_string(layout.fields) + " columns; " +
      (spec.hasHeaderRow ? "header on line " + std::to_string(headerLine + 1) : std::string("no header row")) +
      ", data from line " + std::to_string(layout.dataStart + 1));
  if (!spec.hasHeaderRow) {
    result.notes.push_back("no column names: give the roles by hand");
    return result;
  }

  // Channel numbers: explicit ones first (a repeated number keeps its first column), then the unnumbered
  // columns of a kind take the free numbers in column order.
  const auto columnName = [&result](int c) {
    return "column " + std::to_string(c + 1) + " '" + result.header[static_cast<std::size_t>(c)] + "'";
  };
  std::map<ColumnRole, std::map<int, int>> channels;  // kind -> channel -> column
  std::map<int, ColumnGuess> guesses;
  std::vector<int> unnumbered;
  int timeColumn = -1;
  for (int c = 0; c < static_cast<int>(result.header.size()); ++c) {
    ColumnGuess g = guessColumn(result.header[static_cast<std::size_t>(c)]);
    if (g.role == ColumnRole::Ignore) {
      result.notes.push_back(columnName(c) + " ignored: " + g.why);
      continue;
    }
    if (g.role == ColumnRole::Time) {
      if (timeColumn >= 0) {
        result.notes.push_back(columnName(c) + " ignored: a second time column");
        continue;
      }
      timeColumn = c;
    } else if (g.channel > 0) {
      auto& taken = channels[g.role];
      if (const auto it = taken.find(g.channel); it != taken.end()) {
        result.notes.push_back(columnName(c) + " ignored: channel " + std::to_string(g.channel) +
                               " is already column " + std::to_string(it->second + 1));
        continue;
      }
      taken[g.channel] = c;
    } else {
      unnumbered.push_back(c);
    }
    guesses[c] = g;
  }
  for (const int c : unnumbered) {
    auto& taken = channels[guesses[c].role];
    int k = 1;
    while (taken.count(k) > 0) ++k;
    if (k > 4) {
      result.notes.push_back(columnName(c) + " ignored: already 4 " + kindName(guesses[c].role) + " channels");
      guesses.erase(c);
      continue;
    }
    taken[k] = c;
    guesses[c].channel = k;
  }
  if (!channels[ColumnRole::Acceleration].empty() && !channels[ColumnRole::Velocity].empty()) {
    for (const auto& [k, c] : channels[ColumnRole::Velocity]) {
      result.notes.push_back(columnName(c) + " ignored: accelerations are used (one motion kind per import)");
      guesses.erase(c);
    }
    channels.erase(ColumnRole::Velocity);
  }

  const auto add = [&](int c) {
    ColumnGuess& g = guesses.at(c);
    std::string unit = g.unit;
    if (unit.empty() && g.role == ColumnRole::Time) {
      const double step = timeStep(lines, layout, c);
      unit = step > 0.0 && step < 1e-3 ? "s" : "ms";
      result.notes.push_back(columnName(c) + ": no unit in the header, " + unit + " assumed from its step");
    } else if (unit.empty()) {
      unit = defaultUnit(g.role);
      result.notes.push_back(columnName(c) + ": no unit in the header, " + unit + " assumed");
    }
    spec.columns.push_back({c, g.role, unit, 1.0});
  };
  if (timeColumn >= 0) add(timeColumn);
  for (const ColumnRole kind : {ColumnRole::Force, ColumnRole::Acceleration, ColumnRole::Velocity})
    for (const auto& [k, c] : channels[kind]) add(c);
  if (timeColumn < 0) result.notes.push_back("no time column: give the sampling rate");
  return result;
}

}  // namespace dm
