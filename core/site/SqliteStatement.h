#pragma once
//! \file SqliteStatement.h
//! One prepared SQLite statement (RAII): bind by 1-based index, step, read columns by 0-based index.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace dm {

//! Owns a sqlite3_stmt; errors throw dm::SiteError naming the database file and SQLite's message.
//! Move-only; made by SqliteConnection::prepare().
class SqliteStatement {
 public:
  SqliteStatement(sqlite3* db, std::string file, std::string_view sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&& other) noexcept;

  SqliteStatement& bind(int index, std::int64_t value);
  SqliteStatement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  SqliteStatement& bind(int index, double value);
  SqliteStatement& bind(int index, std::string_view text);  //!< copied by SQLite
  SqliteStatement& bind(int index, const char* text) { return bind(index, std::string_view(text)); }
  SqliteStatement& bind(int index, const std::string& text) { return bind(index, std::string_view(text)); }
  SqliteStatement& bind(int index, const std::optional<double>& value);  //!< nullopt binds NULL
  SqliteStatement& bindNull(int index);

  //! Runs to the next row: true while a row is available, false when done.
  bool step();
  //! step() expecting no row (INSERT, UPDATE, DELETE).
  void run();
  //! Ready to run again with new bindings.
  void reset();

  [[nodiscard]] bool isNull(int column) const;
  [[nodiscard]] std::int64_t int64(int column) const;
  [[nodiscard]] double real(int column) const;
  [[nodiscard]] std::optional<double> optReal(int column) const;  //!< nullopt for NULL
  [[nodiscard]] std::string text(int column) const;               //!< "" for NULL

 private:
  [[noreturn]] void fail(const std::string& what) const;

  sqlite3* m_db = nullptr;
  sqlite3_stmt* m_stmt = nullptr;
  std::string m_file;
};

}  // namespace dm
