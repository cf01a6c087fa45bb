#include "site/SqliteTransaction.h"

namespace dm {

SqliteTransaction::SqliteTransaction(SqliteConnection& connection) : m_connection(connection) {
  m_connection.exec("BEGIN IMMEDIATE");
}

SqliteTransaction::~SqliteTransaction() {
  if (m_done) return;
  try {
    m_connection.exec("ROLLBACK");
  } catch (...) {  // NOLINT(bugprone-empty-catch): a failed rollback leaves SQLite's own automatic rollback
  }
}

void SqliteTransaction::commit() {
  m_connection.exec("COMMIT");
  m_done = true;
}

}  // namespace dm
