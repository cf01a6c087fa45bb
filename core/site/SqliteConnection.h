#pragma once
//! \file SqliteConnection.h
//! One open SQLite database file (RAII): statements, plain SQL, the last row id. Errors throw
//! dm::SiteError naming the file and SQLite's message.

#include <cstdint>
#include <string>
#include <string_view>

#include "site/SqliteStatement.h"

struct sqlite3;

namespace dm {

class SqliteConnection {
 public:
  //! How to open: an existing file only (read-write), create it when missing, or an existing file for reading
  //! only (every write fails with a dm::SiteError).
  enum class Mode { OpenExisting, CreateIfMissing, ReadOnly };

  //! Opens \p path with extended result codes and a busy timeout (another process holding the write lock
  //! is waited for, not reported at once). Throws dm::SiteError.
  SqliteConnection(std::string path, Mode mode);
  ~SqliteConnection();
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;
  SqliteConnection(SqliteConnection&& other) noexcept;
  SqliteConnection& operator=(SqliteConnection&& other) noexcept;

  [[nodiscard]] const std::string& path() const { return m_path; }
  //! Runs one or more statements without results (schema, PRAGMA settings).
  void exec(const std::string& sql);
  [[nodiscard]] SqliteStatement prepare(std::string_view sql) const;
  //! The single integer a query such as "PRAGMA user_version" returns.
  [[nodiscard]] std::int64_t queryInt(std::string_view sql) const;
  //! The single text a query such as "PRAGMA integrity_check" returns.
  [[nodiscard]] std::string queryText(std::string_view sql) const;
  [[nodiscard]] std::int64_t lastInsertId() const;
  //! Rows changed by the last INSERT, UPDATE or DELETE.
  [[nodiscard]] int changes() const;

 private:
  void close() noexcept;

  sqlite3* m_db = nullptr;
  std::string m_path;
};

}  // namespace dm
