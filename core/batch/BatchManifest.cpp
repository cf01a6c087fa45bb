#include "batch/BatchManifest.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "batch/SiteBlowRef.h"
#include "record/CsvTokenizer.h"
#include "record/LineReader.h"
#include "record/RecordError.h"

namespace dm {

namespace {

constexpr long kMaxManifestLine = 1L << 16;  // a path or three per line: longer is not a manifest

std::string rowName(int index) { return "row " + std::to_string(index); }

}  // namespace

BatchManifest BatchManifest::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path, 0, "cannot open the manifest");
  LineReader reader(in, path, kMaxManifestLine);
  CsvTokenizer tokenizer(',');
  std::string raw;
  std::vector<std::string> header;
  while (reader.next(raw))
    if (!CsvTokenizer::trim(raw).empty()) break;
  if (CsvTokenizer::trim(raw).empty()) throw RecordError(path, 0, "empty manifest (no header row)");
  if (!tokenizer.split(raw, header)) throw RecordError(path, reader.lineNumber(), "malformed header row");
  int recordCol = -1, methodCol = -1, elementsCol = -1;
  std::vector<std::string> unknown;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& name = header[c];
    int* slot = name == "record"     ? &recordCol
                : name == "method"   ? &methodCol
                : name == "elements" ? &elementsCol
                                     : nullptr;
    if (slot == nullptr) {
      unknown.push_back("'" + name + "'");
      continue;
    }
    if (*slot >= 0) throw RecordError(path, reader.lineNumber(), "column '" + name + "' appears twice");
    *slot = static_cast<int>(c);
  }
  if (recordCol < 0) throw RecordError(path, reader.lineNumber(), "no 'record' column in the header");
  if (!unknown.empty()) {
    std::string names;
    for (const std::string& u : unknown) names += (names.empty() ? "" : ", ") + u;
    throw RecordError(path, reader.lineNumber(), "unknown column(s) " + names + " (known: record, method, elements)");
  }

  BatchManifest m;
  m.m_path = path;
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  std::vector<std::string> cells;
  while (reader.next(raw)) {
    if (CsvTokenizer::trim(raw).empty()) continue;
    const int line = reader.lineNumber();
    ManifestRow row;
    row.index = static_cast<int>(m.m_rows.size());
    row.line = line;
    const std::string where = rowName(row.index) + ": ";
    if (!tokenizer.split(raw, cells)) throw RecordError(path, line, where + "malformed row (unbalanced quotes)");
    if (cells.size() != header.size())
      throw RecordError(
          path, line, where + std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    row.record = cells[static_cast<std::size_t>(recordCol)];
    if (row.record.empty()) throw RecordError(path, line, where + "empty record");
    if (SiteBlowRef::isSiteRecord(row.record)) {
      try {
        row.site = SiteBlowRef::parse(row.record, folder);
      } catch (const std::invalid_argument& e) {
        throw RecordError(path, line, where + "'" + row.record + "': " + e.what());
      }
      row.recordPath = row.site->sitePath;
    } else {
      row.recordPath = (folder / row.record).lexically_normal().string();
    }
    if (methodCol >= 0 && !cells[static_cast<std::size_t>(methodCol)].empty()) {
      const std::string& v = cells[static_cast<std::size_t>(methodCol)];
      if (v != "auto" && v != "thesis")
        throw RecordError(path, line, where + "method '" + v + "' is not auto or thesis");
      row.method = parseMatchMethod(v);
    }
    if (elementsCol >= 0 && !cells[static_cast<std::size_t>(elementsCol)].empty()) {
      const std::string& v = cells[static_cast<std::size_t>(elementsCol)];
      int n = 0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
      if (ec != std::errc() || end != v.data() + v.size())
        throw RecordError(path, line, where + "elements '" + v + "' is not a whole number");
      row.elements = n;
    }
    m.m_rows.push_back(std::move(row));
  }
  if (m.m_rows.empty()) throw RecordError(path, 0, "the manifest has a header but no rows");
  return m;
}

}  // namespace dm
