#include "record/LineReader.h"

#include "record/RecordError.h"

namespace dm {

LineReader::LineReader(std::istream& in, std::string sourceName, long maxLineLength)
    : m_in(in), m_source(std::move(sourceName)), m_maxLineLength(maxLineLength) {}

bool LineReader::next(std::string& line) {
  line.clear();
  std::streambuf* buf = m_in.rdbuf();
  if (buf == nullptr || !m_in.good()) return false;
  using Traits = std::char_traits<char>;
  bool any = false;
  // Read through the streambuf so an absurdly long line is refused before it is held in memory.
  for (;;) {
    const auto ch = buf->sbumpc();
    if (Traits::eq_int_type(ch, Traits::eof())) {
      m_in.setstate(std::ios::eofbit);
      break;
    }
    any = true;
    if (Traits::to_char_type(ch) == '\n') break;
    line.push_back(Traits::to_char_type(ch));
    if (static_cast<long>(line.size()) > m_maxLineLength) {
      throw RecordError(m_source, m_line + 1, "line longer than " + std::to_string(m_maxLineLength) + " characters");
    }
  }
  if (!any) return false;
  ++m_line;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (m_line == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
  // Text files from instruments and spreadsheets are sometimes UTF-16: say so instead of failing later
  // on the first field (a UTF-16 BOM, or the NUL bytes of ASCII text in UTF-16).
  if (m_line == 1 && (line.compare(0, 2, "\xFF\xFE") == 0 || line.compare(0, 2, "\xFE\xFF") == 0 ||
                      line.find('\0') != std::string::npos))
    throw RecordError(m_source, 1, "the file is UTF-16 (or binary), not UTF-8 text: save it as UTF-8 or ASCII");
  return true;
}

}  // namespace dm
