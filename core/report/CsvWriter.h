#pragma once
//! \file CsvWriter.h
//! Rows of comma-separated values (RFC 4180): fields holding a comma, a quote or a line break are quoted,
//! with quotes doubled, and numbers are written with 10 significant digits in the C locale's form ("0.03", not
//! the 0.029999999999999645 of an exact round trip, nor "0,03"). The one place of that rule for the report's
//! CSV exports.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace dm {

//! Writes rows to a stream; lines end with "\n".
class CsvWriter {
 public:
  //! Writes to \p out (not owned; must outlive the writer).
  explicit CsvWriter(std::ostream& out) : m_out(out) {}

  //! One row of text fields, each quoted as needed.
  void row(const std::vector<std::string>& fields);
  //! \p value quoted as RFC 4180 asks: in quotes, with quotes doubled, when it holds ',', '"', CR or LF.
  [[nodiscard]] static std::string quote(const std::string& value);
  //! Significant digits of number(): far below any measurement's resolution, and readable.
  static constexpr int kSignificantDigits = 10;
  //! \p value with kSignificantDigits digits, trailing zeros dropped ("1.25", "-3e-05"); an empty field
  //! without a value or for a value that is not finite (a spreadsheet reads an empty cell, not "nan").
  [[nodiscard]] static std::string number(std::optional<double> value);

 private:
  std::ostream& m_out;
};

}  // namespace dm
