#include "record/RecordReader.h"

#include "record/MetadataBlock.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "record/CsvTokenizer.h"
#include "record/LineReader.h"
#include "record/RecordError.h"

namespace dm {

namespace {

//! A name for a message: long or binary garbage is cut, so that an error stays one readable line.
std::string clip(const std::string& text) {
  std::string out;
  for (char ch : text.substr(0, 60)) out += (static_cast<unsigned char>(ch) < 32) ? '?' : ch;
  return text.size() > 60 ? out + "..." : out;
}

constexpr const char* kMagic = "# deltamatch-record";

std::string trim(const std::string& s) { return std::string(CsvTokenizer::trim(s)); }

enum class ColumnKind { Time, Force, Acceleration, Velocity };

struct Column {
  ColumnKind kind = ColumnKind::Time;
  int channel = 0;      // 1..4 for signal channels
  double factor = 1.0;  // file unit -> SI
  bool usUnit = false;  // unit belongs to the US customary system
  std::string name;
};

const char* kindName(ColumnKind k) {
  switch (k) {
    case ColumnKind::Time:
      return "time";
    case ColumnKind::Force:
      return "force";
    case ColumnKind::Acceleration:
      return "accel";
    case ColumnKind::Velocity:
      return "velocity";
  }
  return "?";
}

Column parseColumn(const std::string& name, const std::string& src, int line) {
  Column c;
  c.name = name;
  if (name.rfind("t_", 0) == 0) {
    const std::string unit = name.substr(2);
    c.kind = ColumnKind::Time;
    if (unit == "s") return c;
    if (unit == "ms") {
      c.factor = units::ms;
      return c;
    }
    throw RecordError(src, line,
                      "unknown unit '" + clip(unit) + "' in time column '" + clip(name) + "' (expected s or ms)");
  }
  // <kind><digits>_<unit>, parsed by hand: std::regex recurses per character and overflowed the stack
  // on a fuzzed 35 kB column name (regression file tests/data/bad/record/fuzz_long_column_name.csv).
  std::string kind;
  for (const char* k : {"force", "accel", "velocity"})
    if (name.rfind(k, 0) == 0) kind = k;
  std::size_t pos = kind.size();
  while (pos < name.size() && name[pos] >= '0' && name[pos] <= '9') ++pos;
  if (kind.empty() || pos == kind.size() || pos >= name.size() || name[pos] != '_') {
    throw RecordError(src, line,
                      "unknown column '" + clip(name) +
                          "' (expected t_s or t_ms, forceK_<N|kN|kip>, accelK_<mps2|g> or velocityK_<mps|ftps>)");
  }
  const std::string digits = name.substr(kind.size(), pos - kind.size());
  const std::string unit = name.substr(pos + 1);
  c.channel = digits.size() == 1 ? digits[0] - '0' : 0;
  if (c.channel < 1 || c.channel > 4)
    throw RecordError(src, line, "channel number " + digits + " in column '" + name + "' is outside 1..4");
  struct UnitDef {
    const char* unit;
    double factor;
    bool us;
  };
  struct KindDef {
    ColumnKind kind;
    std::vector<UnitDef> units;
    const char* expected;
  };
  static const std::map<std::string, KindDef> kinds = {
      {"force",
       {ColumnKind::Force, {{"N", 1.0, false}, {"kN", units::kN, false}, {"kip", units::kip, true}}, "N, kN or kip"}},
      {"accel", {ColumnKind::Acceleration, {{"mps2", 1.0, false}, {"g", units::g, false}}, "mps2 or g"}},
      {"velocity", {ColumnKind::Velocity, {{"mps", 1.0, false}, {"ftps", units::ft, true}}, "mps or ftps"}},
  };
  const KindDef& def = kinds.at(kind);
  c.kind = def.kind;
  for (const UnitDef& u : def.units) {
    if (unit == u.unit) {
      c.factor = u.factor;
      c.usUnit = u.us;
      return c;
    }
  }
  throw RecordError(src, line,
                    "unknown unit '" + clip(unit) + "' in column '" + clip(name) + "' (expected " + def.expected + ")");
}

//! One pile quantity given by one of several alternative keys.
struct PileValue {
  std::optional<double> si;
  std::string key;
  int line = 0;
};

struct PileKey {
  PileValue* target;
  double factor;
  bool us;
};

double parsePositive(const std::string& key, const std::string& value, const std::string& src, int line) {
  const auto v = CsvTokenizer::parseNumber(value);
  if (!v) throw RecordError(src, line, "metadata '" + key + "': non-numeric value '" + value + "'");
  if (!std::isfinite(*v)) throw RecordError(src, line, "metadata '" + key + "': value '" + value + "' is not finite");
  if (!(*v > 0.0)) throw RecordError(src, line, "metadata '" + key + "' must be positive, got '" + value + "'");
  return *v;
}

std::vector<std::string> splitOn(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t pos = s.find(sep, start);
    parts.push_back(trim(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start)));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return parts;
}

std::vector<PileSegment> parseSegments(const std::string& value, const std::string& src, int line) {
  std::vector<PileSegment> segments;
  for (const std::string& part : splitOn(value, ';')) {
    if (part.empty() && segments.size() > 0) continue;  // tolerate a trailing ';'
    const auto fields = splitOn(part, ',');
    if (fields.size() != 4) {
      throw RecordError(src, line,
                        "metadata 'pile.segments': segment " + std::to_string(segments.size() + 1) + " has " +
                            std::to_string(fields.size()) + " values, expected 4 (L_m, A_m2, E_Pa, rho_kgpm3)");
    }
    PileSegment s;
    s.length_m = parsePositive("pile.segments", fields[0], src, line);
    s.area_m2 = parsePositive("pile.segments", fields[1], src, line);
    s.modulus_Pa = parsePositive("pile.segments", fields[2], src, line);
    s.density_kgpm3 = parsePositive("pile.segments", fields[3], src, line);
    segments.push_back(s);
  }
  return segments;
}

}  // namespace

Record RecordReader::readFile(const std::string& path) const {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw RecordError(path, 0, "is a folder, not a record file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open file");
  return read(in, path);
}

Record RecordReader::read(std::istream& in, const std::string& src) const {
  LineReader reader(in, src, m_limits.maxLineLength);
  std::string raw;
  if (!reader.next(raw)) throw RecordError(src, 0, "empty file");
  {
    const std::string first = trim(raw);
    if (first.rfind(kMagic, 0) == 0) {
      const std::string version = trim(first.substr(std::string(kMagic).size()));
      if (version != "1")
        throw RecordError(src, 1, "unsupported deltamatch-record version '" + version + "' (expected 1)");
    } else {
      // Most files without the line are instrument or spreadsheet CSVs: say where those are read.
      throw RecordError(src, 1,
                        "missing header line '# deltamatch-record 1': a generic CSV/ASCII file is read with "
                        "File \u2192 Import CSV/ASCII\u2026 (deltamatch-cli import)");
    }
  }

  Record rec;
  bool usUnits = false;
  PileValue length, area, modulus, density;
  std::optional<std::vector<PileSegment>> segments;
  const std::map<std::string, PileKey> pileKeys = {
      {"pile.length_m", {&length, 1.0, false}},
      {"pile.length_ft", {&length, units::ft, true}},
      {"pile.area_m2", {&area, 1.0, false}},
      {"pile.area_in2", {&area, units::in2, true}},
      {"pile.modulus_Pa", {&modulus, 1.0, false}},
      {"pile.modulus_psi", {&modulus, units::psi, true}},
      {"pile.density_kgpm3", {&density, 1.0, false}},
      {"pile.unit_weight_pcf", {&density, units::pcf, true}},
      // Wave speeds are stored as c here and turned into a density (E / c^2) once E is known.
      {"pile.wave_speed_mps", {&density, 1.0, false}},
      {"pile.wave_speed_ftps", {&density, units::ft, true}},
  };
  // Metadata block: '# key: value' lines; '#' lines without a colon are comments.
  const bool haveHeader =
      readMetadataBlock(reader, src, raw, [&](const std::string& key, const std::string& value, int line) {
        if (key == "name") {
          rec.name = value;
        } else if (key == "blow") {
          rec.blow = value;
        } else if (key == "pile.segments") {
          segments = parseSegments(value, src, line);
        } else if (const auto pk = pileKeys.find(key); pk != pileKeys.end()) {
          PileValue& target = *pk->second.target;
          if (target.si) {
            throw RecordError(
                src, line,
                "metadata '" + key + "' conflicts with '" + target.key + "' on line " + std::to_string(target.line));
          }
          target.si = parsePositive(key, value, src, line) * pk->second.factor;
          target.key = key;
          target.line = line;
          usUnits = usUnits || pk->second.us;
        } else {
          rec.extraMetadata.emplace_back(key, value);
        }
      });
  if (!haveHeader) {
    throw RecordError(src, reader.lineNumber(),
                      "missing column header line (e.g. 't_s,force1_kN,accel1_mps2') after the metadata");
  }

  // Column header.
  const int headerLine = reader.lineNumber();
  CsvTokenizer tokenizer(',');
  std::vector<std::string> cells;
  if (!tokenizer.split(raw, cells)) throw RecordError(src, headerLine, "malformed column header line");
  // A spreadsheet export with ';' as the list separator: one cell holding the whole header.
  if (cells.size() == 1 && cells.front().find(';') != std::string::npos)
    throw RecordError(src, headerLine, "the column header uses ';' between columns; this format uses ','");
  if (!cells.empty() && CsvTokenizer::parseNumber(cells.front())) {
    throw RecordError(src, headerLine,
                      "missing column header line (e.g. 't_s,force1_kN,accel1_mps2'): found data instead");
  }
  std::vector<Column> columns;
  int timeColumn = -1;
  std::map<std::pair<ColumnKind, int>, int> channelColumn;
  for (size_t i = 0; i < cells.size(); ++i) {
    Column c = parseColumn(cells[i], src, headerLine);
    const int col = static_cast<int>(i);
    if (c.kind == ColumnKind::Time) {
      if (timeColumn >= 0) throw RecordError(src, headerLine, "duplicate time column '" + c.name + "'");
      timeColumn = col;
    } else {
      const auto key = std::make_pair(c.kind, c.channel);
      if (const auto it = channelColumn.find(key); it != channelColumn.end()) {
        throw RecordError(src, headerLine,
                          "duplicate channel " + std::string(kindName(c.kind)) + std::to_string(c.channel) +
                              " (columns " + std::to_string(it->second + 1) + " and " + std::to_string(col + 1) + ")");
      }
      channelColumn[key] = col;
    }
    usUnits = usUnits || c.usUnit;
    columns.push_back(c);
  }
  if (timeColumn < 0) throw RecordError(src, headerLine, "no time column (t_s or t_ms)");
  const auto countOf = [&](ColumnKind k) {
    int n = 0;
    for (const auto& [key, col] : channelColumn) n += key.first == k ? 1 : 0;
    return n;
  };
  const int nForce = countOf(ColumnKind::Force);
  const int nAccel = countOf(ColumnKind::Acceleration);
  const int nVel = countOf(ColumnKind::Velocity);
  if (nForce == 0) throw RecordError(src, headerLine, "no force column (forceK_<N|kN|kip>)");
  if (nAccel > 0 && nVel > 0)
    throw RecordError(src, headerLine, "acceleration and velocity columns mixed; use one motion kind");
  if (nAccel + nVel == 0)
    throw RecordError(src, headerLine, "no motion column (accelK_<mps2|g> or velocityK_<mps|ftps>)");
  const ColumnKind motionKind = nAccel > 0 ? ColumnKind::Acceleration : ColumnKind::Velocity;
  for (const ColumnKind k : {ColumnKind::Force, motionKind}) {
    const int n = countOf(k);
    for (int ch = 1; ch <= n; ++ch) {
      if (!channelColumn.count({k, ch})) {
        throw RecordError(src, headerLine,
                          std::string(kindName(k)) + " channels must be numbered 1.." + std::to_string(n) + "; " +
                              kindName(k) + std::to_string(ch) + " is missing");
      }
    }
  }

  // Pile: 'pile.segments' overrides the uniform keys; otherwise all four uniform quantities are needed.
  if (segments) {
    rec.pile = PileModel(*segments);
  } else {
    const auto need = [&](const PileValue& v, const char* keys) {
      if (!v.si) throw RecordError(src, headerLine, std::string("missing pile metadata: ") + keys);
    };
    need(length, "pile.length_m (or pile.length_ft)");
    need(area, "pile.area_m2 (or pile.area_in2)");
    need(modulus, "pile.modulus_Pa (or pile.modulus_psi)");
    need(density, "pile.density_kgpm3 (or pile.unit_weight_pcf, pile.wave_speed_mps, pile.wave_speed_ftps)");
    double rho = *density.si;
    if (density.key.rfind("pile.wave_speed", 0) == 0) rho = *modulus.si / (rho * rho);
    rec.pile = PileModel::uniform(*length.si, *area.si, *modulus.si, rho);
  }

  // Data rows.
  std::vector<std::vector<double>> values(columns.size());
  long rows = 0;
  int previousLine = 0;
  while (reader.next(raw)) {
    const int line = reader.lineNumber();
    const std::string text = trim(raw);
    if (text.empty()) continue;
    if (text[0] == '#') throw RecordError(src, line, "comment or metadata line after the column header");
    if (rows >= m_limits.maxSamples)
      throw RecordError(src, line, "more than " + std::to_string(m_limits.maxSamples) + " samples");
    if (!tokenizer.split(raw, cells)) throw RecordError(src, line, "malformed CSV row (unbalanced quotes)");
    if (cells.size() != columns.size()) {
      throw RecordError(src, line,
                        "ragged row: " + std::to_string(cells.size()) + " fields, the column header has " +
                            std::to_string(columns.size()));
    }
    for (size_t i = 0; i < cells.size(); ++i) {
      const auto v = CsvTokenizer::parseNumber(cells[i]);
      if (!v) throw RecordError(src, line, "non-numeric value '" + cells[i] + "' in column '" + columns[i].name + "'");
      if (!std::isfinite(*v))
        throw RecordError(src, line, "non-finite value '" + cells[i] + "' in column '" + columns[i].name + "'");
      values[i].push_back(*v * columns[i].factor);
    }
    auto& t = values[static_cast<size_t>(timeColumn)];
    if (t.size() > 1 && !(t[t.size() - 1] > t[t.size() - 2])) {
      throw RecordError(src, line,
                        "time not increasing: " + cells[static_cast<size_t>(timeColumn)] + " in column '" +
                            columns[static_cast<size_t>(timeColumn)].name + "' after the row on line " +
                            std::to_string(previousLine));
    }
    previousLine = line;
    ++rows;
  }
  if (rows < 3) throw RecordError(src, 0, "fewer than 3 samples (got " + std::to_string(rows) + ")");

  const auto toVector = [](const std::vector<double>& v) {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  rec.time_s = toVector(values[static_cast<size_t>(timeColumn)]);
  for (int ch = 1; ch <= nForce; ++ch)
    rec.force_N.push_back(toVector(values[static_cast<size_t>(channelColumn.at({ColumnKind::Force, ch}))]));
  for (int ch = 1; ch <= countOf(motionKind); ++ch)
    rec.motion.push_back(toVector(values[static_cast<size_t>(channelColumn.at({motionKind, ch}))]));
  rec.motionKind = motionKind == ColumnKind::Acceleration ? MotionKind::Acceleration : MotionKind::Velocity;
  rec.sourceUnits = usUnits ? units::System::US : units::System::SI;
  return rec;
}

}  // namespace dm
