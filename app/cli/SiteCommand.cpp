// deltamatch-cli site create|import|export|list: the site database (.dmsite, issue #19), one SQLite file
// for all piles, events and blows of a site.
//   site create FILE.dmsite --name NAME [--units si|us] [--notes TEXT]
//   site import FILE.dmsite PROJECT.dmproj --pile P --event eod|restrike|bor --date YYYY-MM-DD[THH:MM]
//               [--hammer TEXT] [--required-kN X | --required-kip X] [--no-screen]
//   site export FILE.dmsite --pile P --event eod|restrike|bor [--date D] --out OUT.dmproj
//   site list FILE.dmsite [--json OUT]   (counts from the indices: no record is read)

#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "CliCommands.h"
#include "DeltaMatchVersion.h"
#include "project/ProjectFile.h"
#include "site/SiteDatabase.h"
#include "units/Units.h"

namespace dm::cli {

namespace {

struct SiteCliOptions {
  std::string file;
  std::string name;
  std::string units = "si";
  std::string notes;
  std::string project;
  std::string pile;
  std::string event = "eod";
  std::string date;
  std::string hammer;
  std::optional<double> required_kN;
  std::optional<double> required_kip;
  bool noScreen = false;
  std::string out;
  std::string json;
};

SiteEventKind siteCliKind(const std::string& text) {
  try {
    return siteEventKindFromString(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--event: ") + e.what());
  }
}

void runSiteCreate(const SiteCliOptions& opt) {
  SiteHeader h;
  h.name = opt.name;
  h.units = opt.units == "us" ? units::System::US : units::System::SI;
  h.notes = opt.notes;
  (void)SiteDatabase::create(opt.file, h, DM_VERSION_STRING);
  std::printf("created site \"%s\" in %s\n", opt.name.c_str(), opt.file.c_str());
}

void runSiteImport(const SiteCliOptions& opt) {
  SiteImportOptions io;
  io.pileName = opt.pile;
  io.kind = siteCliKind(opt.event);
  io.dateTime = opt.date;
  io.hammer = opt.hammer;
  if (opt.required_kN) io.requiredCapacity_N = *opt.required_kN * units::kN;
  if (opt.required_kip) io.requiredCapacity_N = *opt.required_kip * units::kip;
  io.screenQuality = !opt.noScreen;
  io.validate();
  SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);  // before reading: a bad site fails fast
  const Project project = ProjectFile::read(opt.project);
  const std::int64_t eventId = db.importProject(project, io);
  std::printf("imported %zu blows of %s into pile %s, %s %s (event %lld)\n", project.blows.size(), opt.project.c_str(),
              opt.pile.c_str(), describe(io.kind).c_str(), opt.date.c_str(), static_cast<long long>(eventId));
}

void runSiteExport(const SiteCliOptions& opt) {
  const SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);
  const Project p = db.exportProject(db.findEvent(opt.pile, siteCliKind(opt.event), opt.date));
  ProjectFile::write(p, opt.out);
  std::printf("exported %zu blows of pile %s, %s %s to %s\n", p.blows.size(), opt.pile.c_str(), opt.event.c_str(),
              p.site.testDate.c_str(), opt.out.c_str());
}

void runSiteList(const SiteCliOptions& opt) {
  const SiteDatabase db = SiteDatabase::open(opt.file, DM_VERSION_STRING);
  const SiteHeader h = db.site();
  const bool us = h.units == units::System::US;
  const double force = us ? units::kip : units::kN;
  const char* forceUnit = us ? "kip" : "kN";
  std::printf("site \"%s\" (%s units)\n", h.name.c_str(), us ? "us" : "si");
  nlohmann::json piles = nlohmann::json::array();
  for (const SitePileSummary& p : db.listPiles()) {
    std::string required = "-";
    if (p.requiredCapacity_N) {
      std::array<char, 64> buf{};
      std::snprintf(buf.data(), buf.size(), "%.0f %s", *p.requiredCapacity_N / force, forceUnit);
      required = buf.data();
    }
    std::printf("pile %s  hammer %s  required %s  %lld events  %lld blows\n", p.name.c_str(),
                p.hammer.empty() ? "-" : p.hammer.c_str(), required.c_str(), static_cast<long long>(p.eventCount),
                static_cast<long long>(p.blowCount));
    nlohmann::json events = nlohmann::json::array();
    for (const SiteEvent& e : db.events(p.id)) {
      std::printf("  %-8s %-16s %lld blows  %lld matched\n", toString(e.kind).c_str(), e.dateTime.c_str(),
                  static_cast<long long>(e.blowCount), static_cast<long long>(e.matchedCount));
      events.push_back(
          {{"kind", toString(e.kind)}, {"date_time", e.dateTime}, {"blows", e.blowCount}, {"matched", e.matchedCount}});
    }
    piles.push_back({{"name", p.name},
                     {"hammer", p.hammer},
                     {"required_capacity_N", p.requiredCapacity_N ? nlohmann::json(*p.requiredCapacity_N) : nullptr},
                     {"blows", p.blowCount},
                     {"events", events}});
  }
  if (!opt.json.empty()) {
    const nlohmann::json j = {{"site", {{"name", h.name}, {"units", us ? "us" : "si"}, {"notes", h.notes}}},
                              {"piles", piles}};
    writeFileAtomically(opt.json, j.dump(2) + "\n");
  }
}

}  // namespace

void registerSite(CLI::App& app) {
  CLI::App* site = app.add_subcommand("site", "The site database (.dmsite): piles, events, blows and results");
  site->require_subcommand(1);

  auto create = std::make_shared<SiteCliOptions>();
  CLI::App* c = site->add_subcommand("create", "Create a new site file");
  c->add_option("FILE", create->file, "the new .dmsite file (must not exist)")->required();
  c->add_option("--name", create->name, "site name")->required();
  c->add_option("--units", create->units, "display units: si (default) or us")
      ->check(CLI::IsMember({"si", "us"}, CLI::ignore_case));
  c->add_option("--notes", create->notes, "free text");
  c->callback([create]() { runSiteCreate(*create); });

  auto import = std::make_shared<SiteCliOptions>();
  CLI::App* i = site->add_subcommand("import", "Add a project's blows to a pile as a new event");
  i->add_option("FILE", import->file, "the .dmsite file")->required();
  i->add_option("PROJECT", import->project, "the .dmproj project to import")->required();
  i->add_option("--pile", import->pile, "pile name (created when missing)")->required();
  i->add_option("--event", import->event, "eod (end of drive, default), restrike or bor (beginning of restrike)");
  i->add_option("--date", import->date, "date of the event, YYYY-MM-DD[THH:MM]")->required();
  i->add_option("--hammer", import->hammer, "hammer of a new pile (default: the project's site data)");
  auto* requiredKn = i->add_option("--required-kN", import->required_kN, "required capacity of a new pile, kN");
  i->add_option("--required-kip", import->required_kip, "required capacity of a new pile, kip")->excludes(requiredKn);
  i->add_flag("--no-screen", import->noScreen, "do not run the data-quality screen on the records");
  i->callback([import]() { runSiteImport(*import); });

  auto exp = std::make_shared<SiteCliOptions>();
  CLI::App* e = site->add_subcommand("export", "Write one event's blows as a project (.dmproj)");
  e->add_option("FILE", exp->file, "the .dmsite file")->required();
  e->add_option("--pile", exp->pile, "pile name")->required();
  e->add_option("--event", exp->event, "eod (default), restrike or bor");
  e->add_option("--date", exp->date, "the event's date, when the pile has several of that kind");
  e->add_option("--out", exp->out, "the project file to write")->required();
  e->callback([exp]() { runSiteExport(*exp); });

  auto list = std::make_shared<SiteCliOptions>();
  CLI::App* l = site->add_subcommand("list", "List piles, events and blow counts (reads no record)");
  l->add_option("FILE", list->file, "the .dmsite file")->required();
  l->add_option("--json", list->json, "also write the listing as JSON to this file");
  l->callback([list]() { runSiteList(*list); });

  registerSiteDrive(*site);
}

}  // namespace dm::cli
