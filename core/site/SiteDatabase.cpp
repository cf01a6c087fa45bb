#include "site/SiteDatabase.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "project/ProjectFile.h"
#include "quality/QualityScreen.h"
#include "record/RecordWriter.h"
#include "site/SiteError.h"
#include "site/SiteEventResult.h"
#include "site/SqliteTransaction.h"

namespace dm {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

//! One schema step: the SQL that brings version toVersion - 1 to toVersion.
struct SiteMigration {
  int toVersion = 0;
  const char* sql = "";
};

// Large columns last: SQLite reads a row's columns in order, so listings that stop before record_csv
// never read its overflow pages.
constexpr const char* kSiteSchemaV1 = R"sql(
CREATE TABLE site (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL,
  units TEXT NOT NULL CHECK (units IN ('si', 'us')),
  notes TEXT NOT NULL DEFAULT ''
);
INSERT INTO site (id, name, units) VALUES (1, '', 'si');
CREATE TABLE piles (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (name <> ''),
  hammer TEXT NOT NULL DEFAULT '',
  required_capacity_N REAL,
  notes TEXT NOT NULL DEFAULT '',
  pile_json TEXT NOT NULL
);
CREATE TABLE events (
  id INTEGER PRIMARY KEY,
  pile_id INTEGER NOT NULL REFERENCES piles (id) ON DELETE CASCADE,
  kind TEXT NOT NULL CHECK (kind IN ('eod', 'restrike', 'bor')),
  date_time TEXT NOT NULL,
  notes TEXT NOT NULL DEFAULT '',
  UNIQUE (pile_id, kind, date_time)
);
CREATE TABLE blows (
  id INTEGER PRIMARY KEY,
  event_id INTEGER NOT NULL REFERENCES events (id) ON DELETE CASCADE,
  blow_number INTEGER NOT NULL CHECK (blow_number > 0),
  depth_m REAL,
  blows_per_025m REAL,
  stroke_m REAL,
  energy_J REAL,
  embedment_m REAL,
  data_quality TEXT CHECK (data_quality IN ('pass', 'warn', 'fail')),
  source_path TEXT NOT NULL DEFAULT '',
  notes TEXT NOT NULL DEFAULT '',
  markers_json TEXT NOT NULL,
  conditioning_json TEXT NOT NULL,
  record_csv TEXT NOT NULL,
  UNIQUE (event_id, blow_number)
);
CREATE TABLE solutions (
  id INTEGER PRIMARY KEY,
  blow_id INTEGER NOT NULL REFERENCES blows (id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  method TEXT NOT NULL,
  preferred INTEGER NOT NULL DEFAULT 0 CHECK (preferred IN (0, 1)),
  solution_json TEXT NOT NULL
);
CREATE INDEX solutions_blow ON solutions (blow_id);
CREATE TABLE results (
  solution_id INTEGER PRIMARY KEY REFERENCES solutions (id) ON DELETE CASCADE,
  capacity_N REAL NOT NULL,
  shaft_N REAL NOT NULL,
  toe_N REAL NOT NULL,
  smith_shaft_spm REAL,
  smith_toe_spm REAL,
  quake_shaft_m REAL,
  quake_toe_m REAL,
  match_quality REAL NOT NULL,
  data_quality TEXT CHECK (data_quality IN ('pass', 'warn', 'fail')),
  software_version TEXT NOT NULL
);
)sql";

// Version 2 (issue #19 section 2): the driving log of each pile, one row per depth increment.
constexpr const char* kSiteSchemaV2 = R"sql(
CREATE TABLE driving_log (
  pile_id INTEGER NOT NULL REFERENCES piles (id) ON DELETE CASCADE,
  row_index INTEGER NOT NULL CHECK (row_index >= 0),
  from_depth_m REAL NOT NULL,
  depth_m REAL NOT NULL CHECK (depth_m > from_depth_m),
  blows_per_025m REAL NOT NULL CHECK (blows_per_025m >= 0),
  stroke_m REAL CHECK (stroke_m > 0),
  PRIMARY KEY (pile_id, row_index)
);
)sql";

//! Version k + 1 is kSiteMigrations[k]; a new schema appends a step (never edits an old one).
constexpr std::array<SiteMigration, 2> kSiteMigrations{{{1, kSiteSchemaV1}, {2, kSiteSchemaV2}}};
static_assert(kSiteMigrations.back().toVersion == SiteDatabase::kVersion);

json sitePileJson(const PileModel& pile) {
  json segments = json::array();
  for (const PileSegment& s : pile.segments())
    segments.push_back({{"length_m", s.length_m},
                        {"area_m2", s.area_m2},
                        {"modulus_Pa", s.modulus_Pa},
                        {"density_kgpm3", s.density_kgpm3}});
  json out = {{"segments", segments}};
  if (!pile.plug().empty())
    out["plug"] = {{"mass_kg", pile.plug().mass_kg}, {"damping_Nspm", pile.plug().damping_Nspm}};
  if (!pile.splices().empty()) {
    json splices = json::array();
    for (const PileSplice& s : pile.splices())
      splices.push_back({{"depth_m", s.depth_m}, {"slack_m", s.slack_m}, {"tension_limit_N", s.tensionLimit_N}});
    out["splices"] = splices;
  }
  if (!pile.crackZones().empty()) {
    json zones = json::array();
    for (const PileCrackZone& z : pile.crackZones())
      zones.push_back({{"top_m", z.top_m}, {"bottom_m", z.bottom_m}, {"tension_ratio", z.tensionRatio}});
    out["cracked"] = zones;
  }
  return out;
}

//! "cracked": [{"top_m", "bottom_m", "tension_ratio"}], each value checked, the errors naming the key
//! ("cracked[0].tension_ratio: ...").
std::vector<PileCrackZone> siteCrackZones(const json& arr, double length_m) {
  if (!arr.is_array()) throw std::invalid_argument("cracked: expected an array");
  std::vector<PileCrackZone> zones;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string at = "cracked[" + std::to_string(i) + "]";
    const json& z = arr[i];
    if (!z.is_object()) throw std::invalid_argument(at + ": expected an object");
    for (auto it = z.begin(); it != z.end(); ++it)
      if (it.key() != "top_m" && it.key() != "bottom_m" && it.key() != "tension_ratio")
        throw std::invalid_argument(at + ": unknown key \"" + it.key() + "\"");
    const auto number = [&](const char* key) {
      if (!z.contains(key)) throw std::invalid_argument(at + ": missing \"" + key + "\"");
      if (!z[key].is_number()) throw std::invalid_argument(at + "." + key + ": expected a number");
      return z[key].get<double>();
    };
    PileCrackZone zone{number("top_m"), number("bottom_m"), number("tension_ratio")};
    if (!(zone.tensionRatio > 0.0 && zone.tensionRatio <= 1.0))
      throw std::invalid_argument(at + ".tension_ratio: must be in (0, 1] (E in tension / E), got " +
                                  std::to_string(zone.tensionRatio));
    try {
      zone.validate(length_m);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at + ": " + e.what());
    }
    zones.push_back(zone);
  }
  return zones;
}

PileModel sitePileFromJson(const std::string& text, const std::string& file, const std::string& where) {
  try {
    const json j = json::parse(text);
    std::vector<PileSegment> segments;
    for (const json& s : j.at("segments"))
      segments.push_back({s.at("length_m").get<double>(), s.at("area_m2").get<double>(),
                          s.at("modulus_Pa").get<double>(), s.at("density_kgpm3").get<double>()});
    if (segments.empty()) return {};
    PileModel pile(std::move(segments));
    if (j.contains("plug"))
      pile.setPlug({j["plug"].at("mass_kg").get<double>(), j["plug"].at("damping_Nspm").get<double>()});
    if (j.contains("splices")) {
      std::vector<PileSplice> splices;
      for (const json& s : j["splices"])
        splices.push_back(
            {s.at("depth_m").get<double>(), s.at("slack_m").get<double>(), s.at("tension_limit_N").get<double>()});
      pile.setSplices(std::move(splices));
    }
    if (j.contains("cracked")) pile.setCrackZones(siteCrackZones(j["cracked"], pile.length()));
    return pile;
  } catch (const json::exception& e) {
    throw SiteError(file, where + ": invalid pile data: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw SiteError(file, where + ": invalid pile data: " + e.what());
  }
}

std::optional<std::string> siteQualityText(const std::optional<QualityStatus>& q) {
  if (!q) return std::nullopt;
  return toString(*q);
}

void siteBindOptText(SqliteStatement& s, int index, const std::optional<std::string>& text) {
  if (text)
    s.bind(index, *text);
  else
    s.bindNull(index);
}

std::optional<QualityStatus> siteQualityOf(const SqliteStatement& s, int column) {
  if (s.isNull(column)) return std::nullopt;
  return qualityStatusFromString(s.text(column));
}

//! SQLite stores NaN as NULL; the results' J and Q are NaN where they do not apply.
double siteRealOrNan(const SqliteStatement& s, int column) {
  return s.optReal(column).value_or(std::numeric_limits<double>::quiet_NaN());
}

std::string siteUnitsText(units::System u) { return u == units::System::US ? "us" : "si"; }

void siteCheckOptional(const std::optional<double>& v, const char* what, bool positive) {
  if (v && (!std::isfinite(*v) || *v < 0.0 || (positive && *v == 0.0)))
    throw std::invalid_argument(std::string("site blow: ") + what + " must be finite and " +
                                (positive ? "> 0" : ">= 0"));
}

}  // namespace

SiteDatabase::SiteDatabase(SqliteConnection db, std::string softwareVersion)
    : m_db(std::move(db)), m_softwareVersion(softwareVersion.empty() ? "unknown" : std::move(softwareVersion)) {}

SiteDatabase SiteDatabase::create(const std::string& path, const SiteHeader& site, const std::string& softwareVersion) {
  std::error_code ec;
  if (fs::exists(path, ec)) throw SiteError(path, "already exists (open it, or remove it first)");
  SiteDatabase db(SqliteConnection(path, SqliteConnection::Mode::CreateIfMissing), softwareVersion);
  try {
    db.configure();
    db.migrate();
    db.setSite(site);
  } catch (...) {
    // A half-made site is no site: leave nothing behind.
    db.m_db = SqliteConnection(":memory:", SqliteConnection::Mode::CreateIfMissing);
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix, ec);
    throw;
  }
  return db;
}

SiteDatabase SiteDatabase::open(const std::string& path, const std::string& softwareVersion) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw SiteError(path, "no such site file");
  SiteDatabase db(SqliteConnection(path, SqliteConnection::Mode::OpenExisting), softwareVersion);
  db.configure();
  db.migrate();
  return db;
}

SiteDatabase SiteDatabase::openReadOnly(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw SiteError(path, "no such site file");
  SiteDatabase db(SqliteConnection(path, SqliteConnection::Mode::ReadOnly), "");
  std::int64_t applicationId = 0;
  std::int64_t version = 0;
  std::int64_t objects = 0;
  db.readSchemaInfo(applicationId, version, objects);
  db.checkSiteFile(applicationId, version, objects);
  if (version < 1) throw SiteError(path, "not a DeltaMatch site file (no site schema yet)");
  return db;
}

void SiteDatabase::readSchemaInfo(std::int64_t& applicationId, std::int64_t& version, std::int64_t& objects) const {
  try {  // the first read: a file that is not SQLite fails here ("file is not a database")
    applicationId = m_db.queryInt("PRAGMA application_id");
    version = m_db.queryInt("PRAGMA user_version");
    objects = m_db.queryInt("SELECT count(*) FROM sqlite_master");
  } catch (const SiteError& e) {
    throw SiteError(path(), "not a DeltaMatch site file (" + e.reason() + ")");
  }
}

void SiteDatabase::checkSiteFile(std::int64_t applicationId, std::int64_t version, std::int64_t objects) const {
  if (applicationId != kApplicationId && (applicationId != 0 || version != 0 || objects != 0))
    throw SiteError(path(), "not a DeltaMatch site file (an SQLite database of another program)");
  if (version > kVersion)
    throw SiteError(path(), "written by a newer DeltaMatch (site version " + std::to_string(version) +
                                "; this build reads up to " + std::to_string(kVersion) + ")");
}

void SiteDatabase::configure() {
  std::int64_t applicationId = 0;
  std::int64_t version = 0;
  std::int64_t objects = 0;
  readSchemaInfo(applicationId, version, objects);
  checkSiteFile(applicationId, version, objects);
  // WAL: a reader never blocks the writer and a killed writer leaves the last commit intact. On a file
  // system without shared memory SQLite keeps its rollback journal, which is just as atomic.
  // synchronous FULL: a write is on disk when the call returns, also across a power cut (field data), at
  // one fsync of the WAL per commit (about 4 ms in SiteBench); NORMAL would save that but may lose the
  // last commits on a power cut.
  m_db.exec("PRAGMA foreign_keys = ON; PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL;");
  if (m_db.queryInt("PRAGMA foreign_keys") != 1) throw SiteError(path(), "SQLite was built without foreign keys");
}

void SiteDatabase::migrate() {
  for (const SiteMigration& step : kSiteMigrations) {
    SqliteTransaction tx(m_db);
    // Read inside the write lock: another process may have migrated the file meanwhile.
    if (m_db.queryInt("PRAGMA user_version") >= step.toVersion) continue;
    m_db.exec(step.sql);
    m_db.exec("PRAGMA application_id = " + std::to_string(kApplicationId) +
              "; PRAGMA user_version = " + std::to_string(step.toVersion) + ";");
    tx.commit();
  }
}

SiteHeader SiteDatabase::site() const {
  SqliteStatement s = m_db.prepare("SELECT name, units, notes FROM site WHERE id = 1");
  if (!s.step()) throw SiteError(path(), "the site row is missing");
  SiteHeader h;
  h.name = s.text(0);
  h.units = s.text(1) == "us" ? units::System::US : units::System::SI;
  h.notes = s.text(2);
  return h;
}

void SiteDatabase::setSite(const SiteHeader& site) {
  SqliteTransaction tx(m_db);
  m_db.prepare("UPDATE site SET name = ?1, units = ?2, notes = ?3 WHERE id = 1")
      .bind(1, site.name)
      .bind(2, siteUnitsText(site.units))
      .bind(3, site.notes)
      .run();
  tx.commit();
}

std::int64_t SiteDatabase::insertPile(const SitePile& pile) {
  if (pile.name.empty()) throw std::invalid_argument("site pile: the name is empty");
  if (pile.requiredCapacity_N && !(std::isfinite(*pile.requiredCapacity_N) && *pile.requiredCapacity_N > 0.0))
    throw std::invalid_argument("site pile: the required capacity must be finite and > 0");
  if (findPile(pile.name)) throw SiteError(path(), "there is already a pile \"" + pile.name + "\"");
  m_db.prepare("INSERT INTO piles (name, hammer, required_capacity_N, notes, pile_json) VALUES (?1, ?2, ?3, ?4, ?5)")
      .bind(1, pile.name)
      .bind(2, pile.hammer)
      .bind(3, pile.requiredCapacity_N)
      .bind(4, pile.notes)
      .bind(5, sitePileJson(pile.pile).dump())
      .run();
  return m_db.lastInsertId();
}

std::int64_t SiteDatabase::addPile(const SitePile& pile) {
  SqliteTransaction tx(m_db);
  const std::int64_t id = insertPile(pile);
  tx.commit();
  return id;
}

std::vector<SitePileSummary> SiteDatabase::listPiles() const {
  // Counts from the (pile_id, ...) and (event_id, blow_number) indices: no table row of a blow is read.
  SqliteStatement s = m_db.prepare(
      "SELECT p.id, p.name, p.hammer, p.required_capacity_N,"
      " (SELECT count(*) FROM events e WHERE e.pile_id = p.id),"
      " (SELECT count(*) FROM events e JOIN blows b ON b.event_id = e.id WHERE e.pile_id = p.id)"
      " FROM piles p ORDER BY p.name");
  std::vector<SitePileSummary> out;
  while (s.step()) out.push_back({s.int64(0), s.text(1), s.text(2), s.optReal(3), s.int64(4), s.int64(5)});
  return out;
}

std::optional<std::int64_t> SiteDatabase::findPile(const std::string& name) const {
  SqliteStatement s = m_db.prepare("SELECT id FROM piles WHERE name = ?1");
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return s.int64(0);
}

SitePile SiteDatabase::pile(std::int64_t pileId) const {
  SqliteStatement s =
      m_db.prepare("SELECT id, name, hammer, required_capacity_N, notes, pile_json FROM piles WHERE id = ?1");
  s.bind(1, pileId);
  if (!s.step()) throw SiteError(path(), "no pile with id " + std::to_string(pileId));
  SitePile p;
  p.id = s.int64(0);
  p.name = s.text(1);
  p.hammer = s.text(2);
  p.requiredCapacity_N = s.optReal(3);
  p.notes = s.text(4);
  p.pile = sitePileFromJson(s.text(5), path(), "pile \"" + p.name + "\"");
  return p;
}

void SiteDatabase::deletePile(std::int64_t pileId) {
  SqliteTransaction tx(m_db);
  m_db.prepare("DELETE FROM piles WHERE id = ?1").bind(1, pileId).run();
  if (m_db.changes() != 1) throw SiteError(path(), "no pile with id " + std::to_string(pileId));
  tx.commit();
}

std::int64_t SiteDatabase::insertEvent(const SiteEvent& event) {
  if (!SiteEvent::validDateTime(event.dateTime))
    throw std::invalid_argument("site event: date \"" + event.dateTime +
                                "\" is not YYYY-MM-DD, YYYY-MM-DDTHH:MM or YYYY-MM-DDTHH:MM:SS");
  SqliteStatement pileName = m_db.prepare("SELECT name FROM piles WHERE id = ?1");
  pileName.bind(1, event.pileId);
  if (!pileName.step()) throw SiteError(path(), "no pile with id " + std::to_string(event.pileId));
  SqliteStatement dup = m_db.prepare("SELECT 1 FROM events WHERE pile_id = ?1 AND kind = ?2 AND date_time = ?3");
  dup.bind(1, event.pileId).bind(2, toString(event.kind)).bind(3, event.dateTime);
  if (dup.step())
    throw SiteError(path(), "pile \"" + pileName.text(0) + "\" already has " +
                                (event.kind == SiteEventKind::EndOfDrive ? std::string("an ") : std::string("a ")) +
                                describe(event.kind) + " event on " + event.dateTime);
  m_db.prepare("INSERT INTO events (pile_id, kind, date_time, notes) VALUES (?1, ?2, ?3, ?4)")
      .bind(1, event.pileId)
      .bind(2, toString(event.kind))
      .bind(3, event.dateTime)
      .bind(4, event.notes)
      .run();
  return m_db.lastInsertId();
}

std::int64_t SiteDatabase::addEvent(const SiteEvent& event) {
  SqliteTransaction tx(m_db);
  const std::int64_t id = insertEvent(event);
  tx.commit();
  return id;
}

std::vector<SiteEvent> SiteDatabase::events(std::int64_t pileId) const {
  SqliteStatement s = m_db.prepare(
      "SELECT e.id, e.pile_id, e.kind, e.date_time, e.notes,"
      " (SELECT count(*) FROM blows b WHERE b.event_id = e.id),"
      " (SELECT count(*) FROM blows b WHERE b.event_id = e.id AND EXISTS"
      "   (SELECT 1 FROM solutions s JOIN results r ON r.solution_id = s.id WHERE s.blow_id = b.id))"
      " FROM events e WHERE e.pile_id = ?1 ORDER BY e.date_time, e.id");
  s.bind(1, pileId);
  std::vector<SiteEvent> out;
  while (s.step()) {
    SiteEvent e;
    e.id = s.int64(0);
    e.pileId = s.int64(1);
    e.kind = siteEventKindFromString(s.text(2));
    e.dateTime = s.text(3);
    e.notes = s.text(4);
    e.blowCount = s.int64(5);
    e.matchedCount = s.int64(6);
    out.push_back(std::move(e));
  }
  return out;
}

std::int64_t SiteDatabase::insertSolution(std::int64_t blowId, const ProjectSolution& solution,
                                          const std::optional<SiteResult>& result) {
  // The JSON of the project file's solution object: one form, read back by the project file's parser.
  ProjectBlow holder;
  holder.solutions.push_back(solution);
  const json solutionJson = ProjectFile::blowToJson(holder, "", false)["solutions"][0];
  if (solution.preferred)
    m_db.prepare("UPDATE solutions SET preferred = 0 WHERE blow_id = ?1 AND preferred = 1").bind(1, blowId).run();
  m_db.prepare("INSERT INTO solutions (blow_id, name, method, preferred, solution_json) VALUES (?1, ?2, ?3, ?4, ?5)")
      .bind(1, blowId)
      .bind(2, solution.name)
      .bind(3, solution.method)
      .bind(4, solution.preferred ? 1 : 0)
      .bind(5, solutionJson.dump())
      .run();
  const std::int64_t id = m_db.lastInsertId();
  if (result) {
    SqliteStatement s = m_db.prepare(
        "INSERT INTO results (solution_id, capacity_N, shaft_N, toe_N, smith_shaft_spm, smith_toe_spm,"
        " quake_shaft_m, quake_toe_m, match_quality, data_quality, software_version)"
        " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
    s.bind(1, id)
        .bind(2, result->capacity_N)
        .bind(3, result->shaft_N)
        .bind(4, result->toe_N)
        .bind(5, result->smithShaft_spm)
        .bind(6, result->smithToe_spm)
        .bind(7, result->quakeShaft_m)
        .bind(8, result->quakeToe_m)
        .bind(9, result->matchQuality);
    siteBindOptText(s, 10, siteQualityText(result->dataQuality));
    s.bind(11, result->softwareVersion.empty() ? m_softwareVersion : result->softwareVersion);
    s.run();
  }
  return id;
}

std::int64_t SiteDatabase::addSolution(std::int64_t blowId, const ProjectSolution& solution,
                                       const std::optional<SiteResult>& result) {
  SqliteTransaction tx(m_db);
  SqliteStatement exists = m_db.prepare("SELECT 1 FROM blows WHERE id = ?1");
  exists.bind(1, blowId);
  if (!exists.step()) throw SiteError(path(), "no blow with id " + std::to_string(blowId));
  const std::int64_t id = insertSolution(blowId, solution, result);
  tx.commit();
  return id;
}

int SiteDatabase::replaceSolutions(const std::vector<SiteSolutionWrite>& writes) {
  SqliteTransaction tx(m_db);
  int replaced = 0;
  for (const SiteSolutionWrite& w : writes) {
    SqliteStatement exists = m_db.prepare("SELECT 1 FROM blows WHERE id = ?1");
    exists.bind(1, w.blowId);
    if (!exists.step()) throw SiteError(path(), "no blow with id " + std::to_string(w.blowId));
    // The results rows go with their solutions (ON DELETE CASCADE).
    m_db.prepare("DELETE FROM solutions WHERE blow_id = ?1 AND name = ?2 AND method = ?3")
        .bind(1, w.blowId)
        .bind(2, w.solution.name)
        .bind(3, w.solution.method)
        .run();
    replaced += m_db.changes();
    insertSolution(w.blowId, w.solution, w.result);
  }
  tx.commit();
  return replaced;
}

std::optional<std::int64_t> SiteDatabase::findBlow(std::int64_t eventId, int number) const {
  SqliteStatement s = m_db.prepare("SELECT id FROM blows WHERE event_id = ?1 AND blow_number = ?2");
  s.bind(1, eventId).bind(2, number);
  if (!s.step()) return std::nullopt;
  return s.int64(0);
}

std::int64_t SiteDatabase::insertBlow(const SiteBlow& blow) {
  if (blow.number < 1) throw std::invalid_argument("site blow: the blow number must be >= 1");
  siteCheckOptional(blow.depth_m, "the depth", false);
  siteCheckOptional(blow.blowsPer025m, "the blow count", false);
  siteCheckOptional(blow.stroke_m, "the stroke", true);
  siteCheckOptional(blow.energy_J, "the energy", true);
  blow.blow.record.validate();
  SqliteStatement event = m_db.prepare("SELECT 1 FROM events WHERE id = ?1");
  event.bind(1, blow.eventId);
  if (!event.step()) throw SiteError(path(), "no event with id " + std::to_string(blow.eventId));
  SqliteStatement dup = m_db.prepare("SELECT 1 FROM blows WHERE event_id = ?1 AND blow_number = ?2");
  dup.bind(1, blow.eventId).bind(2, blow.number);
  if (dup.step()) throw SiteError(path(), "the event already has a blow number " + std::to_string(blow.number));

  ProjectBlow withoutSolutions = blow.blow;
  withoutSolutions.solutions.clear();
  const json j = ProjectFile::blowToJson(withoutSolutions, "", false);
  std::ostringstream csv;
  RecordWriter(blow.blow.record.sourceUnits).write(blow.blow.record, csv);
  std::string source;
  if (!blow.blow.recordPath.empty()) source = fs::absolute(blow.blow.recordPath).lexically_normal().string();
  SqliteStatement s = m_db.prepare(
      "INSERT INTO blows (event_id, blow_number, depth_m, blows_per_025m, stroke_m, energy_J, embedment_m,"
      " data_quality, source_path, notes, markers_json, conditioning_json, record_csv)"
      " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
  s.bind(1, blow.eventId)
      .bind(2, blow.number)
      .bind(3, blow.depth_m)
      .bind(4, blow.blowsPer025m)
      .bind(5, blow.stroke_m)
      .bind(6, blow.energy_J)
      .bind(7, blow.blow.embedment_m);
  siteBindOptText(s, 8, siteQualityText(blow.dataQuality));
  s.bind(9, source)
      .bind(10, blow.blow.notes)
      .bind(11, j.at("markers").dump())
      .bind(12, j.contains("conditioning") ? j["conditioning"].dump() : std::string("null"))
      .bind(13, csv.str());
  s.run();
  const std::int64_t id = m_db.lastInsertId();
  for (const ProjectSolution& sol : blow.blow.solutions) {
    std::optional<SiteResult> result;
    if (sol.hasResults) {  // invalid soil throws here: the whole blow is rolled back
      result = SiteResult::of(sol, blow.blow.record.pile);
      result->dataQuality = blow.dataQuality;
      result->softwareVersion = m_softwareVersion;
    }
    insertSolution(id, sol, result);
  }
  return id;
}

std::int64_t SiteDatabase::addBlow(const SiteBlow& blow) {
  SqliteTransaction tx(m_db);
  const std::int64_t id = insertBlow(blow);
  tx.commit();
  return id;
}

std::vector<SiteBlowSummary> SiteDatabase::blowSummaries(std::int64_t eventId) const {
  // The shown result is the one the project's navigator shows (the preferred solution), or the newest
  // result when none is preferred; solutions_blow makes it one index look-up per blow.
  SqliteStatement s = m_db.prepare(
      "SELECT b.id, b.blow_number, b.depth_m, b.data_quality, r.capacity_N, r.match_quality"
      " FROM blows b LEFT JOIN results r ON r.solution_id = (SELECT s.id FROM solutions s JOIN results x"
      " ON x.solution_id = s.id WHERE s.blow_id = b.id ORDER BY s.preferred DESC, s.id DESC LIMIT 1)"
      " WHERE b.event_id = ?1 ORDER BY b.blow_number");
  s.bind(1, eventId);
  std::vector<SiteBlowSummary> out;
  while (s.step()) {
    SiteBlowSummary b;
    b.id = s.int64(0);
    b.number = static_cast<int>(s.int64(1));
    b.depth_m = s.optReal(2);
    b.dataQuality = siteQualityOf(s, 3);
    b.capacity_N = s.optReal(4);
    b.matchQuality = s.optReal(5);
    b.hasResult = b.capacity_N.has_value();  // capacity_N is NOT NULL in results
    out.push_back(b);
  }
  return out;
}

void SiteDatabase::updateBlowEdits(std::int64_t blowId, const ProjectBlow& blow) {
  ProjectBlow withoutSolutions;  // the JSON of the markers and conditioning, as insertBlow() writes them
  withoutSolutions.impactTime_s = blow.impactTime_s;
  withoutSolutions.precompression_N = blow.precompression_N;
  withoutSolutions.timeShift_s = blow.timeShift_s;
  withoutSolutions.useForceChannel = blow.useForceChannel;
  withoutSolutions.useMotionChannel = blow.useMotionChannel;
  withoutSolutions.zeroLine = blow.zeroLine;
  withoutSolutions.finalSet_m = blow.finalSet_m;
  withoutSolutions.strainZeroAfterBlow = blow.strainZeroAfterBlow;
  withoutSolutions.forceCalibration = blow.forceCalibration;
  withoutSolutions.motionCalibration = blow.motionCalibration;
  const json j = ProjectFile::blowToJson(withoutSolutions, "", false);
  SqliteTransaction tx(m_db);
  SqliteStatement s = m_db.prepare(
      "UPDATE blows SET embedment_m = ?2, notes = ?3, markers_json = ?4, conditioning_json = ?5 WHERE id = ?1");
  s.bind(1, blowId)
      .bind(2, blow.embedment_m)
      .bind(3, blow.notes)
      .bind(4, j.at("markers").dump())
      .bind(5, j.contains("conditioning") ? j["conditioning"].dump() : std::string("null"));
  s.run();
  if (m_db.changes() == 0) throw SiteError(path(), "no blow with id " + std::to_string(blowId));
  tx.commit();
}

std::string SiteDatabase::recordText(std::int64_t blowId) const {
  SqliteStatement s = m_db.prepare("SELECT record_csv FROM blows WHERE id = ?1");
  s.bind(1, blowId);
  if (!s.step()) throw SiteError(path(), "no blow with id " + std::to_string(blowId));
  return s.text(0);
}

SiteBlow SiteDatabase::loadBlow(std::int64_t blowId) const {
  SqliteStatement s = m_db.prepare(
      "SELECT b.id, b.event_id, b.blow_number, b.depth_m, b.blows_per_025m, b.stroke_m, b.energy_J, b.embedment_m,"
      " b.data_quality, b.source_path, b.notes, b.markers_json, b.conditioning_json, b.record_csv, p.name, e.kind"
      " FROM blows b JOIN events e ON e.id = b.event_id JOIN piles p ON p.id = e.pile_id WHERE b.id = ?1");
  s.bind(1, blowId);
  if (!s.step()) throw SiteError(path(), "no blow with id " + std::to_string(blowId));
  SiteBlow out;
  out.id = s.int64(0);
  out.eventId = s.int64(1);
  out.number = static_cast<int>(s.int64(2));
  out.depth_m = s.optReal(3);
  out.blowsPer025m = s.optReal(4);
  out.stroke_m = s.optReal(5);
  out.energy_J = s.optReal(6);
  const std::string where = "pile " + s.text(14) + ", " + s.text(15) + " blow " + std::to_string(out.number);
  json j;
  try {
    out.dataQuality = siteQualityOf(s, 8);
    // Without a source the exported project names a file next to the site that does not exist, so that
    // its reader takes the embedded copy.
    const fs::path site(path());
    j["record"] =
        s.text(9).empty()
            ? (fs::absolute(site).parent_path() / (site.stem().string() + "-blow-" + std::to_string(out.id) + ".csv"))
                  .string()
            : s.text(9);
    j["notes"] = s.text(10);
    j["markers"] = json::parse(s.text(11));
    if (const json c = json::parse(s.text(12)); !c.is_null()) j["conditioning"] = c;
    if (const std::optional<double> e = s.optReal(7)) j["embedment_m"] = *e;
    j["embedded_record"] = s.text(13);
    json solutions = json::array();
    SqliteStatement sol = m_db.prepare("SELECT solution_json, preferred FROM solutions WHERE blow_id = ?1 ORDER BY id");
    sol.bind(1, blowId);
    while (sol.step()) {
      // The column decides: a later preferred solution clears the others' column, not their stored JSON.
      json one = json::parse(sol.text(0));
      one["preferred"] = sol.int64(1) != 0;
      solutions.push_back(std::move(one));
    }
    j["solutions"] = std::move(solutions);
  } catch (const json::exception& e) {
    throw SiteError(path(), where + ": invalid stored JSON: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw SiteError(path(), where + ": " + e.what());
  }
  out.blow = ProjectFile::blowFromJson(j, path(), where, fs::absolute(path()).parent_path().string());
  return out;
}

std::optional<SiteResult> SiteDatabase::result(std::int64_t solutionId) const {
  SqliteStatement s = m_db.prepare(
      "SELECT capacity_N, shaft_N, toe_N, smith_shaft_spm, smith_toe_spm, quake_shaft_m, quake_toe_m, match_quality,"
      " data_quality, software_version FROM results WHERE solution_id = ?1");
  s.bind(1, solutionId);
  if (!s.step()) return std::nullopt;
  SiteResult r;
  r.capacity_N = s.real(0);
  r.shaft_N = s.real(1);
  r.toe_N = s.real(2);
  r.smithShaft_spm = siteRealOrNan(s, 3);
  r.smithToe_spm = siteRealOrNan(s, 4);
  r.quakeShaft_m = siteRealOrNan(s, 5);
  r.quakeToe_m = siteRealOrNan(s, 6);
  r.matchQuality = s.real(7);
  r.dataQuality = siteQualityOf(s, 8);
  r.softwareVersion = s.text(9);
  return r;
}

std::vector<std::int64_t> SiteDatabase::solutionIds(std::int64_t blowId) const {
  SqliteStatement s = m_db.prepare("SELECT id FROM solutions WHERE blow_id = ?1 ORDER BY id");
  s.bind(1, blowId);
  std::vector<std::int64_t> out;
  while (s.step()) out.push_back(s.int64(0));
  return out;
}

std::int64_t SiteDatabase::importProject(const Project& project, const SiteImportOptions& options) {
  options.validate();
  if (project.blows.empty()) throw std::invalid_argument("site import: the project has no blows");
  // Screened before the transaction: the write lock is held for the writes only.
  std::vector<std::optional<QualityStatus>> quality(project.blows.size());
  if (options.screenQuality) {
    const QualityScreen screen;
    for (std::size_t i = 0; i < project.blows.size(); ++i) {
      const ProjectBlow& b = project.blows[i];
      try {
        ScreenOptions so;
        so.conditioning = b.conditioning();
        so.finalSet_m = b.finalSet_m;
        quality[i] = screen.screen(b.record, condition(b.record, so.conditioning), so).overall();
      } catch (const std::invalid_argument&) {
        quality[i] = QualityStatus::Fail;  // a record that cannot be conditioned fails the screen
      }
    }
  }
  SqliteTransaction tx(m_db);
  std::int64_t pileId = 0;
  if (const std::optional<std::int64_t> existing = findPile(options.pileName)) {
    pileId = *existing;
  } else {
    SitePile p;
    p.name = options.pileName;
    p.pile = project.blows.front().record.pile;
    p.hammer = options.hammer.empty() ? project.site.hammer : options.hammer;
    p.requiredCapacity_N = options.requiredCapacity_N;
    pileId = insertPile(p);
  }
  SiteEvent e;
  e.pileId = pileId;
  e.kind = options.kind;
  e.dateTime = options.dateTime;
  e.notes = project.notes;
  const std::int64_t eventId = insertEvent(e);
  for (std::size_t i = 0; i < project.blows.size(); ++i) {
    SiteBlow b;
    b.eventId = eventId;
    b.number = static_cast<int>(i + 1);
    b.dataQuality = quality[i];
    b.blow = project.blows[i];
    insertBlow(b);
  }
  tx.commit();
  return eventId;
}

void SiteDatabase::setDrivingLog(std::int64_t pileId, const DrivingLog& log) {
  SqliteTransaction tx(m_db);
  SqliteStatement exists = m_db.prepare("SELECT 1 FROM piles WHERE id = ?1");
  exists.bind(1, pileId);
  if (!exists.step()) throw SiteError(path(), "no pile with id " + std::to_string(pileId));
  m_db.prepare("DELETE FROM driving_log WHERE pile_id = ?1").bind(1, pileId).run();
  for (std::size_t i = 0; i < log.rows().size(); ++i) {
    const DrivingLogRow& r = log.rows()[i];
    m_db.prepare(
            "INSERT INTO driving_log (pile_id, row_index, from_depth_m, depth_m, blows_per_025m, stroke_m)"
            " VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
        .bind(1, pileId)
        .bind(2, static_cast<std::int64_t>(i))
        .bind(3, r.fromDepth_m)
        .bind(4, r.depth_m)
        .bind(5, r.blowsPer025m)
        .bind(6, r.stroke_m)
        .run();
  }
  tx.commit();
}

DrivingLog SiteDatabase::drivingLog(std::int64_t pileId) const {
  SqliteStatement s = m_db.prepare(
      "SELECT from_depth_m, depth_m, blows_per_025m, stroke_m FROM driving_log WHERE pile_id = ?1 ORDER BY row_index");
  s.bind(1, pileId);
  std::vector<DrivingLogRow> rows;
  while (s.step()) rows.push_back({s.real(0), s.real(1), s.real(2), s.optReal(3)});
  try {
    return DrivingLog(std::move(rows));
  } catch (const std::invalid_argument& e) {
    throw SiteError(path(), "pile id " + std::to_string(pileId) + ": " + e.what());
  }
}

std::vector<SiteBlowResult> SiteDatabase::blowResults(std::int64_t eventId) const {
  // The preferred solution of each blow, else its latest one with results: the one a report shows.
  SqliteStatement s = m_db.prepare(
      "SELECT b.id, b.blow_number, b.depth_m, s.id FROM blows b JOIN solutions s ON s.blow_id = b.id"
      " JOIN results r ON r.solution_id = s.id WHERE b.event_id = ?1"
      " ORDER BY b.blow_number, s.preferred DESC, s.id DESC");
  s.bind(1, eventId);
  std::vector<SiteBlowResult> out;
  while (s.step()) {
    if (!out.empty() && out.back().blowId == s.int64(0)) continue;
    SiteBlowResult b;
    b.blowId = s.int64(0);
    b.number = static_cast<int>(s.int64(1));
    b.depth_m = s.optReal(2);
    b.solutionId = s.int64(3);
    out.push_back(b);
  }
  for (SiteBlowResult& b : out) b.result = *result(b.solutionId);
  return out;
}

std::vector<SiteEventResult> SiteDatabase::eventResults(std::int64_t pileId) const {
  const SitePile p = pile(pileId);
  std::vector<SiteEventResult> out;
  for (const SiteEvent& e : events(pileId)) {
    SiteEventResult r;
    r.pileName = p.name;
    r.event = e;
    r.blow = representativeBlow(e.kind, blowResults(e.id));
    out.push_back(std::move(r));
  }
  return out;
}

std::int64_t SiteDatabase::findEvent(const std::string& pileName, SiteEventKind kind,
                                     const std::string& dateTime) const {
  const std::optional<std::int64_t> pileId = findPile(pileName);
  if (!pileId) throw SiteError(path(), "no pile \"" + pileName + "\"");
  std::vector<std::int64_t> found;
  std::vector<std::string> dates;
  for (const SiteEvent& e : events(*pileId))
    if (e.kind == kind && (dateTime.empty() || e.dateTime == dateTime)) {
      found.push_back(e.id);
      dates.push_back(e.dateTime);
    }
  if (found.empty())
    throw SiteError(path(), "pile \"" + pileName + "\" has no " + describe(kind) + " event" +
                                (dateTime.empty() ? std::string() : " on " + dateTime));
  if (found.size() > 1) {
    std::string list;
    for (const std::string& d : dates) list += (list.empty() ? "" : ", ") + d;
    throw SiteError(path(), "pile \"" + pileName + "\" has " + std::to_string(found.size()) + " " + describe(kind) +
                                " events (" + list + "): give the date");
  }
  return found.front();
}

Project SiteDatabase::exportProject(std::int64_t eventId) const {
  SqliteStatement s = m_db.prepare(
      "SELECT e.pile_id, e.kind, e.date_time, e.notes, p.name, p.hammer FROM events e JOIN piles p ON p.id = e.pile_id"
      " WHERE e.id = ?1");
  s.bind(1, eventId);
  if (!s.step()) throw SiteError(path(), "no event with id " + std::to_string(eventId));
  const SiteHeader header = site();
  Project p;
  p.name = s.text(4) + " " + s.text(1) + " " + s.text(2);
  p.units = header.units;
  p.notes = s.text(3);
  p.site.site = header.name;
  p.site.pile = s.text(4);
  p.site.testDate = s.text(2);
  p.site.hammer = s.text(5);
  for (const SiteBlowSummary& b : blowSummaries(eventId)) p.blows.push_back(loadBlow(b.id).blow);
  return p;
}

}  // namespace dm
