// deltamatch-cli site log|add-blows|match|chart|summary|export-csv|demo (issue #19 section 2):
//   site log FILE.dmsite --pile P DRIVELOG.csv
//   site add-blows FILE.dmsite --pile P --event eod|restrike|bor --date D RECORD... [--no-screen]
//   site match FILE.dmsite --pile P --event E [--date D] [--every N] [--method auto|thesis] [--elements N]
//              [--skip-matched]
//   site chart FILE.dmsite --pile P --kind depth|setup --out FILE.png|svg|pdf [--units si|us] [--size WxH]
//   site summary FILE.dmsite [--units si|us] [--json OUT]
//   site export-csv FILE.dmsite --out FILE.csv [--units si|us]
//   site demo OUT_DIR [--seed S] [--piles N]
// Without --units a command shows the site's own units.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "CliCommands.h"
#include "CliFigures.h"
#include "DeltaMatchVersion.h"
#include "drive/DrivingLogReader.h"
#include "record/RecordReader.h"
#include "site/DemoSite.h"
#include "site/SetupAnalysis.h"
#include "site/SiteBlowImport.h"
#include "site/SiteCapacityProfile.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"
#include "site/SiteMatcher.h"
#include "site/SiteResultsCsv.h"
#include "site/SiteSummary.h"
#include "synth/RecordGenerator.h"
#include "units/Units.h"

namespace dm::cli {

namespace {

namespace fs = std::filesystem;

struct SiteDriveOptions {
  std::string file;
  std::string pile;
  std::string log;
  std::string event = "eod";
  std::string date;
  std::vector<std::string> records;
  bool noScreen = false;
  int every = 1;
  std::string method = "auto";
  int elements = 10;
  bool skipMatched = false;
  std::string kind;
  std::string out;
  std::string units;  // "" = the site's
  std::string size = "1000x800";
  std::string json;
  std::uint64_t seed = 19;
  int piles = 12;
};

SiteEventKind driveKind(const std::string& text) {
  try {
    return siteEventKindFromString(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--event: ") + e.what());
  }
}

units::System driveUnits(const SiteDatabase& db, const std::string& text) {
  return text.empty() ? db.site().units : units::parseSystem(text);
}

//! Force and length scales and names of \p system for printed tables.
struct DriveScale {
  double force = units::kN;
  double length = 1.0;
  const char* forceUnit = "kN";
  const char* lengthUnit = "m";
};

DriveScale driveScale(units::System system) {
  if (system == units::System::US) return {units::kip, units::ft, "kip", "ft"};
  return {};
}

std::int64_t drivePile(const SiteDatabase& db, const std::string& name) {
  const std::optional<std::int64_t> id = db.findPile(name);
  if (!id) throw SiteError(db.path(), "no pile \"" + name + "\"");
  return *id;
}

//! The event of the pile of \p kind on \p date, made when missing.
std::int64_t driveEnsureEvent(SiteDatabase& db, std::int64_t pileId, SiteEventKind kind, const std::string& date) {
  for (const SiteEvent& e : db.events(pileId))
    if (e.kind == kind && e.dateTime == date) return e.id;
  SiteEvent e;
  e.pileId = pileId;
  e.kind = kind;
  e.dateTime = date;
  return db.addEvent(e);
}

void runSiteLog(const SiteDriveOptions& opt) {
  SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);
  const DrivingLog log = DrivingLogReader::readFile(opt.log);  // all read before anything is written
  std::optional<std::int64_t> pileId = db.findPile(opt.pile);
  if (!pileId) {
    SitePile p;
    p.name = opt.pile;
    pileId = db.addPile(p);
    std::printf("created pile %s (no pile model yet: add-blows takes the first record's)\n", opt.pile.c_str());
  }
  db.setDrivingLog(*pileId, log);
  const DriveScale s = driveScale(db.site().units);
  std::printf("driving log of pile %s: %zu rows, %.2f .. %.2f %s, %.0f blows\n", opt.pile.c_str(), log.rows().size(),
              log.rows().front().fromDepth_m / s.length, log.finalDepth_m() / s.length, s.lengthUnit, log.totalBlows());
}

void runSiteAddBlows(const SiteDriveOptions& opt) {
  SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);
  const SiteEventKind kind = driveKind(opt.event);
  if (!SiteEvent::validDateTime(opt.date))
    throw InputError("--date: \"" + opt.date + "\" is not YYYY-MM-DD, YYYY-MM-DDTHH:MM or YYYY-MM-DDTHH:MM:SS");
  std::vector<Record> records;
  for (const std::string& path : opt.records) records.push_back(RecordReader().readFile(path));
  std::optional<std::int64_t> pileId = db.findPile(opt.pile);
  if (!pileId) {
    SitePile p;
    p.name = opt.pile;
    p.pile = records.front().pile;
    pileId = db.addPile(p);
  }
  const std::int64_t eventId = driveEnsureEvent(db, *pileId, kind, opt.date);
  const DriveScale s = driveScale(db.site().units);
  for (const SiteBlowSummary& b : SiteBlowImport::add(db, eventId, records, opt.records, !opt.noScreen)) {
    if (b.depth_m)
      std::printf("pile %s %s blow %d at %.2f %s\n", opt.pile.c_str(), toString(kind).c_str(), b.number,
                  *b.depth_m / s.length, s.lengthUnit);
    else
      std::printf("pile %s %s blow %d (depth not known)\n", opt.pile.c_str(), toString(kind).c_str(), b.number);
  }
}

void driveMatchEvent(SiteDatabase& db, std::int64_t eventId, const SiteMatchOptions& options, const std::string& what,
                     units::System system) {
  const DriveScale s = driveScale(system);
  const SiteMatcher matcher(options);
  const std::vector<SiteBlowResult> done = matcher.matchEvent(db, eventId, [&](const SiteBlowResult& b) {
    std::printf("%s blow %d: R_o = %.1f %s (shaft %.1f, toe %.1f), MQ %.4f, data quality %s\n", what.c_str(), b.number,
                b.result.capacity_N / s.force, s.forceUnit, b.result.shaft_N / s.force, b.result.toe_N / s.force,
                b.result.matchQuality, b.result.dataQuality ? toString(*b.result.dataQuality).c_str() : "-");
    std::fflush(stdout);  // a long run shows its progress
  });
  std::printf("%s: matched %zu blows\n", what.c_str(), done.size());
}

SiteMatchOptions driveMatchOptions(const SiteDriveOptions& opt) {
  SiteMatchOptions o;
  o.every = opt.every;
  o.method = parseMatchMethod(opt.method);
  o.elements = opt.elements;
  o.skipMatched = opt.skipMatched;
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return o;
}

void runSiteMatch(const SiteDriveOptions& opt) {
  SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);
  const SiteMatchOptions o = driveMatchOptions(opt);
  const std::int64_t eventId = db.findEvent(opt.pile, driveKind(opt.event), opt.date);
  driveMatchEvent(db, eventId, o, "pile " + opt.pile + " " + opt.event, driveUnits(db, opt.units));
}

void runSiteChart(const SiteDriveOptions& opt) {
  const SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);
  const std::int64_t pileId = drivePile(db, opt.pile);
  const units::System system = driveUnits(db, opt.units);
  const FigureSize size = parseFigureSize(opt.size, 96);
  if (opt.kind == "depth") {
    const SiteCapacityProfile profile = SiteCapacityProfile::of(db, pileId);
    if (profile.blows.empty())
      throw InputError(opt.file + ": pile " + opt.pile + " has no matched end-of-drive blow with a depth");
    writeSiteDepthFigure(opt.out, profile, system, size);
  } else {
    const SetupAnalysis analysis(db.eventResults(pileId));
    if (analysis.points().empty()) throw InputError(opt.file + ": pile " + opt.pile + " has no matched event");
    writeSiteSetupFigure(opt.out, opt.pile, analysis, system, size);
  }
  std::printf("wrote %s\n", opt.out.c_str());
}

void runSiteSummary(const SiteDriveOptions& opt) {
  const SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);
  const units::System system = driveUnits(db, opt.units);
  const DriveScale s = driveScale(system);
  const SiteSummary summary(db);
  std::printf("%-10s %-9s %-10s %10s %10s %7s  %s\n", "pile", "event", "date", "capacity", "required", "ratio",
              "verdict");
  nlohmann::json rows = nlohmann::json::array();
  for (const SitePileVerdict& v : summary.verdicts()) {
    const std::optional<double> c = v.capacity_N();
    const std::optional<double> r = v.ratio();
    const std::string verdict = !v.passes() ? (c ? "no requirement" : "not matched") : (*v.passes() ? "pass" : "FAIL");
    std::array<char, 32> cap{}, req{}, ratio{};
    std::snprintf(cap.data(), cap.size(), c ? "%.0f %s" : "-", c ? *c / s.force : 0.0, s.forceUnit);
    std::snprintf(req.data(), req.size(), v.requiredCapacity_N ? "%.0f %s" : "-",
                  v.requiredCapacity_N ? *v.requiredCapacity_N / s.force : 0.0, s.forceUnit);
    std::snprintf(ratio.data(), ratio.size(), r ? "%.2f" : "-", r.value_or(0.0));
    std::printf("%-10s %-9s %-10s %10s %10s %7s  %s\n", v.pileName.c_str(),
                v.governing ? toString(v.governing->event.kind).c_str() : "-",
                v.governing ? v.governing->event.dateTime.c_str() : "-", cap.data(), req.data(), ratio.data(),
                verdict.c_str());
    auto orNull = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
    rows.push_back({{"pile", v.pileName},
                    {"event", v.governing ? nlohmann::json(toString(v.governing->event.kind)) : nlohmann::json()},
                    {"date", v.governing ? nlohmann::json(v.governing->event.dateTime) : nlohmann::json()},
                    {"capacity_N", orNull(c)},
                    {"required_capacity_N", orNull(v.requiredCapacity_N)},
                    {"ratio", orNull(r)},
                    {"passes", v.passes() ? nlohmann::json(*v.passes()) : nlohmann::json()}});
  }
  std::printf("%d pass, %d fail, %zu piles\n", summary.passing(), summary.failing(), summary.verdicts().size());
  if (!opt.json.empty()) {
    writeFileAtomically(opt.json, nlohmann::json({{"piles", rows}}).dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
  }
}

void runSiteExportCsv(const SiteDriveOptions& opt) {
  const SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);
  std::vector<SiteEventResult> rows;
  for (const SitePileSummary& p : db.listPiles())
    for (SiteEventResult& e : db.eventResults(p.id)) rows.push_back(std::move(e));
  std::ostringstream text;
  SiteResultsCsv::write(text, rows, driveUnits(db, opt.units));
  writeFileAtomically(opt.out, text.str());
  std::printf("wrote %zu rows to %s\n", rows.size(), opt.out.c_str());
}

void runSiteDemo(const SiteDriveOptions& opt) {
  DemoSite::Params params;
  params.seed = opt.seed;
  params.piles = opt.piles;
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  const DemoSite demo(params);
  const fs::path dir(opt.out);
  std::error_code ec;
  fs::create_directories(dir / "logs", ec);
  if (ec) throw InputError("cannot create " + (dir / "logs").string() + ": " + ec.message());
  const fs::path sitePath = dir / "demo.dmsite";
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(sitePath.string() + suffix, ec);
  SiteHeader header;
  header.name = "DeltaMatch demonstration site (seed " + std::to_string(opt.seed) + ")";
  header.notes = "made by deltamatch-cli site demo; truth in truth.json (data/site/README.md)";
  SiteDatabase db = SiteDatabase::create(sitePath.string(), header, DM_VERSION_STRING);
  SiteMatchOptions match;
  for (const DemoSite::Pile& p : demo.piles()) {
    // The same steps as a user's: the log file is written and read back, records go in through add-blows.
    const fs::path logPath = dir / "logs" / (p.name + ".csv");
    writeFileAtomically(logPath.string(), DemoSite::drivingLogCsv(p.log));
    std::vector<Record> eod, restrike;
    for (const DemoSite::Blow& b : p.eod)
      eod.push_back(RecordGenerator(SynthModel::fromJson(b.model)).generate().record);
    for (const DemoSite::Blow& b : p.restrike)
      restrike.push_back(RecordGenerator(SynthModel::fromJson(b.model)).generate().record);
    SitePile pile;
    pile.name = p.name;
    pile.pile = eod.front().pile;
    pile.hammer = p.hammer;
    pile.requiredCapacity_N = p.requiredCapacity_N;
    const std::int64_t pileId = db.addPile(pile);
    db.setDrivingLog(pileId, DrivingLogReader::readFile(logPath.string()));
    const std::int64_t eodId = driveEnsureEvent(db, pileId, SiteEventKind::EndOfDrive, p.eodDate);
    SiteBlowImport::add(db, eodId, eod, std::vector<std::string>(eod.size()));
    driveMatchEvent(db, eodId, match, "pile " + p.name + " eod", units::System::SI);
    const std::int64_t restrikeId = driveEnsureEvent(db, pileId, SiteEventKind::Restrike, p.restrikeDate);
    SiteBlowImport::add(db, restrikeId, restrike, std::vector<std::string>(restrike.size()));
    driveMatchEvent(db, restrikeId, match, "pile " + p.name + " restrike", units::System::SI);
  }
  writeFileAtomically((dir / "truth.json").string(), demo.truth().dump(1) + "\n");
  // Fold the write-ahead log into the file, so that the site is one file to commit.
  db.connection().exec("PRAGMA wal_checkpoint(TRUNCATE);");
  std::printf("wrote %s, %s and logs/ (%zu piles)\n", sitePath.string().c_str(), (dir / "truth.json").string().c_str(),
              demo.piles().size());
}

}  // namespace

void registerSiteDrive(CLI::App& site) {
  auto log = std::make_shared<SiteDriveOptions>();
  CLI::App* l = site.add_subcommand(
      "log", "Store a pile's driving log (CSV: depth_m|depth_ft, blows_per_0.25m|blows_per_ft[, stroke_m|stroke_ft])");
  l->add_option("FILE", log->file, "the .dmsite file")->required();
  l->add_option("DRIVELOG", log->log, "the driving log CSV")->required();
  l->add_option("--pile", log->pile, "pile name (created when missing)")->required();
  l->callback([log]() { runSiteLog(*log); });

  auto add = std::make_shared<SiteDriveOptions>();
  CLI::App* a = site.add_subcommand("add-blows", "Add records (deltamatch-record CSV) to a pile's event as blows");
  a->add_option("FILE", add->file, "the .dmsite file")->required();
  a->add_option("RECORD", add->records, "deltamatch-record CSV files")->required();
  a->add_option("--pile", add->pile, "pile name (created when missing)")->required();
  a->add_option("--event", add->event, "eod (default), restrike or bor");
  a->add_option("--date", add->date, "date of the event, YYYY-MM-DD[THH:MM] (the event is made when missing)")
      ->required();
  a->add_flag("--no-screen", add->noScreen, "do not run the data-quality screen on the records");
  a->callback([add]() { runSiteAddBlows(*add); });

  auto match = std::make_shared<SiteDriveOptions>();
  CLI::App* m = site.add_subcommand("match", "Match every N-th blow of an event and store the results");
  m->add_option("FILE", match->file, "the .dmsite file")->required();
  m->add_option("--pile", match->pile, "pile name")->required();
  m->add_option("--event", match->event, "eod (default), restrike or bor");
  m->add_option("--date", match->date, "the event's date, when the pile has several of that kind");
  m->add_option("--every", match->every, "match blows 1, 1+N, 1+2N, ... of the event (default 1: all)")
      ->check(CLI::PositiveNumber);
  m->add_option("--method", match->method, "auto (default) or thesis")->check(CLI::IsMember({"auto", "thesis"}));
  m->add_option("--elements", match->elements, "number of soil elements N (default 10)")->check(CLI::Range(3, 200));
  m->add_flag("--skip-matched", match->skipMatched, "leave out blows that already have a result (resume)");
  m->add_option("--units", match->units, "units of the printed results: si or us (default: the site's)")
      ->check(CLI::IsMember({"si", "us"}));
  m->callback([match]() { runSiteMatch(*match); });

  auto chart = std::make_shared<SiteDriveOptions>();
  CLI::App* c = site.add_subcommand("chart", "Capacity-against-depth or set-up chart of a pile, off-screen");
  c->add_option("FILE", chart->file, "the .dmsite file")->required();
  c->add_option("--pile", chart->pile, "pile name")->required();
  c->add_option("--kind", chart->kind, "depth (end-of-drive blows by depth) or setup (events by time)")
      ->required()
      ->check(CLI::IsMember({"depth", "setup"}));
  c->add_option("--out", chart->out, "the figure file: .png, .svg or .pdf")->required();
  c->add_option("--units", chart->units, "si or us (default: the site's)")->check(CLI::IsMember({"si", "us"}));
  c->add_option("--size", chart->size, "figure size WxH in pixels (default 1000x800)");
  c->callback([chart]() { runSiteChart(*chart); });

  auto summary = std::make_shared<SiteDriveOptions>();
  CLI::App* s = site.add_subcommand("summary", "Piles against their required capacity, worst first");
  s->add_option("FILE", summary->file, "the .dmsite file")->required();
  s->add_option("--units", summary->units, "si or us (default: the site's)")->check(CLI::IsMember({"si", "us"}));
  s->add_option("--json", summary->json, "also write the summary as JSON (SI) to this file");
  s->callback([summary]() { runSiteSummary(*summary); });

  auto csv = std::make_shared<SiteDriveOptions>();
  CLI::App* e = site.add_subcommand("export-csv", "One CSV row per pile and test event (README \"Site files\")");
  e->add_option("FILE", csv->file, "the .dmsite file")->required();
  e->add_option("--out", csv->out, "the CSV file to write")->required();
  e->add_option("--units", csv->units, "si or us (default: the site's)")->check(CLI::IsMember({"si", "us"}));
  e->callback([csv]() { runSiteExportCsv(*csv); });

  auto demo = std::make_shared<SiteDriveOptions>();
  CLI::App* d = site.add_subcommand("demo", "Make the demonstration site (data/site) into OUT_DIR");
  d->add_option("OUT_DIR", demo->out, "folder for demo.dmsite, truth.json and logs/")->required();
  d->add_option("--seed", demo->seed, "generator seed (default 19)");
  d->add_option("--piles", demo->piles, "number of piles (default 12)")->check(CLI::Range(1, 100));
  d->callback([demo]() { runSiteDemo(*demo); });
}

}  // namespace dm::cli
