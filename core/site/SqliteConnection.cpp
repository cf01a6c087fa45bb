#include "site/SqliteConnection.h"

#include <utility>

#include <sqlite3.h>

#include "site/SiteError.h"

namespace dm {

namespace {

//! Long enough for another program's write transaction (one blow is milliseconds), short enough to report.
constexpr int kBusyTimeout_ms = 5000;

}  // namespace

SqliteConnection::SqliteConnection(std::string path, Mode mode) : m_path(std::move(path)) {
  const int flags = (mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE) | SQLITE_OPEN_NOMUTEX |
                    (mode == Mode::CreateIfMissing ? SQLITE_OPEN_CREATE : 0);
  const int rc = sqlite3_open_v2(m_path.c_str(), &m_db, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = m_db ? sqlite3_errmsg(m_db) : sqlite3_errstr(rc);
    close();
    throw SiteError(m_path, "cannot open the site database: " + message);
  }
  sqlite3_extended_result_codes(m_db, 1);
  sqlite3_busy_timeout(m_db, kBusyTimeout_ms);
}

SqliteConnection::~SqliteConnection() { close(); }

SqliteConnection::SqliteConnection(SqliteConnection&& other) noexcept
    : m_db(std::exchange(other.m_db, nullptr)), m_path(std::move(other.m_path)) {}

SqliteConnection& SqliteConnection::operator=(SqliteConnection&& other) noexcept {
  if (this != &other) {
    close();
    m_db = std::exchange(other.m_db, nullptr);
    m_path = std::move(other.m_path);
  }
  return *this;
}

void SqliteConnection::close() noexcept {
  // sqlite3_close_v2 defers the close until every statement is finalized; statements are RAII anyway.
  if (m_db != nullptr) sqlite3_close_v2(m_db);
  m_db = nullptr;
}

void SqliteConnection::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(m_db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : sqlite3_errmsg(m_db);
    sqlite3_free(message);
    throw SiteError(m_path, text);
  }
}

SqliteStatement SqliteConnection::prepare(std::string_view sql) const { return {m_db, m_path, sql}; }

std::int64_t SqliteConnection::queryInt(std::string_view sql) const {
  SqliteStatement s = prepare(sql);
  if (!s.step()) throw SiteError(m_path, "no result from \"" + std::string(sql) + "\"");
  return s.int64(0);
}

std::string SqliteConnection::queryText(std::string_view sql) const {
  SqliteStatement s = prepare(sql);
  if (!s.step()) throw SiteError(m_path, "no result from \"" + std::string(sql) + "\"");
  return s.text(0);
}

std::int64_t SqliteConnection::lastInsertId() const { return sqlite3_last_insert_rowid(m_db); }

int SqliteConnection::changes() const { return sqlite3_changes(m_db); }

}  // namespace dm
