#pragma once
//! \file CsvWriter.h
//! Rows of comma-separated values (RFC 4180): fields holding a comma, a quote or a line break are quoted,
//! with quotes doubled, and numbers are written in their shortest exact form, so that a reader gets the
//! same doubles back. The one place of that rule for the report's CSV exports.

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
  //! \p value in its shortest round-trip form ("1.25", "-3e-05"); an empty field without a value or for a
  //! value that is not finite (a spreadsheet reads an empty cell, not "nan").
  [[nodiscard]] static std::string number(std::optional<double> value);

 private:
  std::ostream& m_out;
};

}  // namespace dm
