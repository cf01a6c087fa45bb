#include "report/CsvWriter.h"

#include <array>
#include <charconv>
#include <cmath>

namespace dm {

void CsvWriter::row(const std::vector<std::string>& fields) {
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0) m_out << ',';
    m_out << quote(fields[k]);
  }
  m_out << '\n';
}

std::string CsvWriter::quote(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
  std::string q = "\"";
  for (const char c : value) {
    if (c == '"') q += '"';
    q += c;
  }
  q += '"';
  return q;
}

std::string CsvWriter::number(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return {};
  // to_chars, not printf: a GUI process runs with the user's locale (Qt sets it), which may write "0,5".
  std::array<char, 32> buf{};
  const auto [end, ec] =
      std::to_chars(buf.data(), buf.data() + buf.size(), *value, std::chars_format::general, kSignificantDigits);
  if (ec != std::errc()) return {};
  return {buf.data(), end};
}

}  // namespace dm
