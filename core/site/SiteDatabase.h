#pragma once
//! \file SiteDatabase.h
//! The site file (`.dmsite`): one SQLite database holding a whole site, its piles, their testing events,
//! the blows of each event with their raw records, and the solutions and results of each blow.
//!
//! Tables (schema version in PRAGMA user_version, SiteDatabase::kVersion): site (one row), piles, events
//! (pile FK), blows (event FK), solutions (blow FK), results (solution FK), driving_log (pile FK, since 2). Deleting a
//! pile deletes its events, blows, solutions and results (ON DELETE CASCADE; foreign keys are enforced). Every write
//! runs in one transaction (all or nothing, also when the program is killed); the file is in WAL mode, so that a reader
//! (the GUI) and a writer (the CLI) can share it.
//!
//! Loaded on demand: listings read no record, no pile model and no solution JSON, and loadBlow() reads one
//! blow's record when asked, so that memory does not grow with the site. Records are stored as the
//! deltamatch-record CSV text RecordWriter writes (the project file's embedded copy): the one documented,
//! validated format with 17 significant digits, readable with the sqlite3 shell, and copied unchanged into
//! an exported project.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drive/DrivingLog.h"
#include "project/Project.h"
#include "site/SiteBlow.h"
#include "site/SiteBlowResult.h"
#include "site/SiteBlowSummary.h"
#include "site/SiteEvent.h"
#include "site/SiteEventResult.h"
#include "site/SiteHeader.h"
#include "site/SiteImportOptions.h"
#include "site/SitePile.h"
#include "site/SitePileSummary.h"
#include "site/SiteResult.h"
#include "site/SiteSolutionWrite.h"
#include "site/SqliteConnection.h"

namespace dm {

class SiteDatabase {
 public:
  //! Schema written by this build. 1: the first schema; 2: adds the driving_log table.
  static constexpr int kVersion = 2;
  //! PRAGMA application_id of a site file ("DMST"): tells a site from any other SQLite database.
  static constexpr std::int32_t kApplicationId = 0x444D5354;

  //! Creates a new site file at \p path with \p site. Throws dm::SiteError when the file exists or cannot
  //! be created. \p softwareVersion is written into each results row this object stores.
  [[nodiscard]] static SiteDatabase create(const std::string& path, const SiteHeader& site,
                                           const std::string& softwareVersion = "");
  //! Opens an existing site file, migrating an older schema (an empty SQLite file is version 0). Throws
  //! dm::SiteError naming the file: missing, not an SQLite database, another program's database, written
  //! by a newer DeltaMatch.
  [[nodiscard]] static SiteDatabase open(const std::string& path, const std::string& softwareVersion = "");
  //! Opens an existing site file for reading only (a batch shard's view: nothing is migrated or written, and
  //! any number of processes may read at once). Throws dm::SiteError naming the file as open(), and for a site
  //! of no schema version yet (an empty SQLite file). Every write method then throws dm::SiteError.
  [[nodiscard]] static SiteDatabase openReadOnly(const std::string& path);

  [[nodiscard]] const std::string& path() const { return m_db.path(); }
  //! The connection, for checks (PRAGMA integrity_check) and tests.
  [[nodiscard]] SqliteConnection& connection() { return m_db; }

  [[nodiscard]] SiteHeader site() const;
  void setSite(const SiteHeader& site);

  //! Adds \p pile; returns its id. Throws dm::SiteError when the name is taken, std::invalid_argument for
  //! an empty name.
  std::int64_t addPile(const SitePile& pile);
  //! All piles by name, with their event and blow counts (no pile model is read).
  [[nodiscard]] std::vector<SitePileSummary> listPiles() const;
  [[nodiscard]] std::optional<std::int64_t> findPile(const std::string& name) const;
  //! Throws dm::SiteError when there is no pile \p pileId.
  [[nodiscard]] SitePile pile(std::int64_t pileId) const;
  //! Deletes the pile and, by cascade, its events, blows, solutions and results.
  void deletePile(std::int64_t pileId);

  //! Adds \p event to its pile; returns its id. Throws std::invalid_argument for a date that is not
  //! ISO-8601, dm::SiteError for a missing pile or a second event of the same kind and date.
  std::int64_t addEvent(const SiteEvent& event);
  //! The events of a pile by date, with their blow counts and how many blows have a result (indices only).
  [[nodiscard]] std::vector<SiteEvent> events(std::int64_t pileId) const;

  //! Adds \p blow to its event with its solutions (each solution with results also gets a results row),
  //! in one transaction; returns its id. Throws std::invalid_argument for a number < 1 or an invalid
  //! record, dm::SiteError for a missing event or a number already used in the event.
  std::int64_t addBlow(const SiteBlow& blow);
  //! The blows of an event by number: id, number, depth, data quality, and R_o and MQ of the shown result
  //! (no record and no solution JSON is read).
  [[nodiscard]] std::vector<SiteBlowSummary> blowSummaries(std::int64_t eventId) const;
  //! One blow with its record and solutions. Throws dm::SiteError for a missing blow, dm::RecordError
  //! naming the site file and the blow when its stored record does not read.
  [[nodiscard]] SiteBlow loadBlow(std::int64_t blowId) const;
  //! Writes what the user edits of a shown blow, its markers, conditioning, notes and embedment (not its
  //! record or solutions), to blow \p blowId in one transaction. Throws dm::SiteError for a missing blow.
  void updateBlowEdits(std::int64_t blowId, const ProjectBlow& blow);
  //! The stored record CSV text of a blow, as written (for checks and export).
  [[nodiscard]] std::string recordText(std::int64_t blowId) const;

  //! Adds one solution (and its results row when given) to a blow, in one transaction; returns the
  //! solution's id. A preferred solution takes the flag from the blow's others.
  std::int64_t addSolution(std::int64_t blowId, const ProjectSolution& solution,
                           const std::optional<SiteResult>& result);
  //! Stores \p writes in one transaction (all or nothing, also when killed): for each, the blow's solutions of
  //! the same name and method are deleted with their results, then the solution is added as addSolution() adds
  //! it, so that storing the same writes again replaces them instead of adding copies. Returns how many earlier
  //! solutions were replaced. Throws dm::SiteError for a missing blow (nothing is then stored).
  int replaceSolutions(const std::vector<SiteSolutionWrite>& writes);
  //! The blow numbered \p number in event \p eventId, if any.
  [[nodiscard]] std::optional<std::int64_t> findBlow(std::int64_t eventId, int number) const;
  //! The results row of a solution, if any.
  [[nodiscard]] std::optional<SiteResult> result(std::int64_t solutionId) const;
  //! The ids of a blow's solutions in the order stored.
  [[nodiscard]] std::vector<std::int64_t> solutionIds(std::int64_t blowId) const;

  //! Puts every blow of \p project into a new event of pile options.pileName (made from the first blow's
  //! pile when missing), numbered 1, 2, ... in project order, with their markers, conditioning, notes,
  //! solutions and results, in one transaction; returns the event's id. Throws std::invalid_argument for
  //! invalid options or a project without blows, dm::SiteError as addEvent().
  std::int64_t importProject(const Project& project, const SiteImportOptions& options);
  //! The blows of one event as a project (the site's name and units, the pile, hammer and date in its site
  //! data); each record is the stored copy (recordPath is where it was imported from).
  [[nodiscard]] Project exportProject(std::int64_t eventId) const;
  //! The event of pile \p pileName of \p kind, and on \p dateTime when given ("" = any). Throws
  //! dm::SiteError when there is none or several match.
  [[nodiscard]] std::int64_t findEvent(const std::string& pileName, SiteEventKind kind,
                                       const std::string& dateTime = "") const;

  //! Replaces the driving log of pile \p pileId (an empty log removes it), in one transaction. Throws
  //! dm::SiteError for a missing pile.
  void setDrivingLog(std::int64_t pileId, const DrivingLog& log);
  //! The driving log of a pile; empty when none was stored.
  [[nodiscard]] DrivingLog drivingLog(std::int64_t pileId) const;
  //! The blows of an event that have a result, by number, each with the result of its preferred solution
  //! (else of its latest solution with results).
  [[nodiscard]] std::vector<SiteBlowResult> blowResults(std::int64_t eventId) const;
  //! The events of a pile by date, each with its representative blow (representativeBlow()).
  [[nodiscard]] std::vector<SiteEventResult> eventResults(std::int64_t pileId) const;

  ~SiteDatabase() = default;
  SiteDatabase(SiteDatabase&&) noexcept = default;
  SiteDatabase& operator=(SiteDatabase&&) noexcept = default;
  SiteDatabase(const SiteDatabase&) = delete;
  SiteDatabase& operator=(const SiteDatabase&) = delete;

 private:
  SiteDatabase(SqliteConnection db, std::string softwareVersion);
  void configure();
  void readSchemaInfo(std::int64_t& applicationId, std::int64_t& version, std::int64_t& objects) const;
  void checkSiteFile(std::int64_t applicationId, std::int64_t version, std::int64_t objects) const;
  void migrate();
  std::int64_t insertPile(const SitePile& pile);
  std::int64_t insertEvent(const SiteEvent& event);
  std::int64_t insertBlow(const SiteBlow& blow);
  std::int64_t insertSolution(std::int64_t blowId, const ProjectSolution& solution,
                              const std::optional<SiteResult>& result);

  SqliteConnection m_db;
  std::string m_softwareVersion;
};

}  // namespace dm
