#pragma once
//! \file SqliteTransaction.h
//! A write transaction (RAII): BEGIN IMMEDIATE on construction, ROLLBACK unless commit() was called, so
//! that every write of the site database is all or nothing, also when an exception leaves the scope.

#include "site/SqliteConnection.h"

namespace dm {

class SqliteTransaction {
 public:
  //! IMMEDIATE takes the write lock at once: a second writer waits (busy timeout) instead of failing at
  //! its first write. Throws dm::SiteError.
  explicit SqliteTransaction(SqliteConnection& connection);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  SqliteTransaction(SqliteTransaction&&) = delete;
  SqliteTransaction& operator=(SqliteTransaction&&) = delete;

  //! Makes the writes durable. Throws dm::SiteError (the transaction is then rolled back).
  void commit();

 private:
  SqliteConnection& m_connection;
  bool m_done = false;
};

}  // namespace dm
