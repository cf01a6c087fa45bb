#include "site/SiteBlowImport.h"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

#include "quality/QualityScreen.h"
#include "record/Conditioning.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"

namespace dm {

namespace {

std::optional<int> wholeBlowNumber(const std::string& text) {
  if (text.empty() || text.size() > 9 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  const int n = std::stoi(text);
  if (n < 1) return std::nullopt;
  return n;
}

}  // namespace

std::vector<SiteBlowSummary> SiteBlowImport::add(SiteDatabase& db, std::int64_t eventId,
                                                 const std::vector<Record>& records,
                                                 const std::vector<std::string>& sourcePaths, bool screen) {
  if (sourcePaths.size() != records.size()) throw std::invalid_argument("site blow import: one source path per record");
  // The event's pile and kind: from its listing (no record is read).
  std::optional<SiteEvent> event;
  for (const SitePileSummary& p : db.listPiles())
    for (const SiteEvent& e : db.events(p.id))
      if (e.id == eventId) event = e;
  if (!event) throw SiteError(db.path(), "no event with id " + std::to_string(eventId));
  const DrivingLog log = db.drivingLog(event->pileId);
  std::set<int> used;
  for (const SiteBlowSummary& b : db.blowSummaries(eventId)) used.insert(b.number);

  std::vector<SiteBlowSummary> out;
  const QualityScreen screener;
  for (std::size_t i = 0; i < records.size(); ++i) {
    SiteBlow b;
    b.eventId = eventId;
    const std::optional<int> own = wholeBlowNumber(records[i].blow);
    b.number = own && used.count(*own) == 0 ? *own : (used.empty() ? 1 : *used.rbegin() + 1);
    if (!log.empty()) {
      if (event->kind == SiteEventKind::EndOfDrive) {
        if (const std::optional<std::size_t> inc = log.incrementOfBlow(b.number)) {
          b.depth_m = log.depthOfBlow_m(b.number);
          b.blowsPer025m = log.rows()[*inc].blowsPer025m;
          b.stroke_m = log.rows()[*inc].stroke_m;
        }
      } else {
        b.depth_m = log.finalDepth_m();
      }
    }
    b.blow.record = records[i];
    b.blow.recordPath = sourcePaths[i];
    if (screen) {
      try {
        ScreenOptions so;
        b.dataQuality = screener.screen(records[i], condition(records[i], so.conditioning), so).overall();
      } catch (const std::invalid_argument&) {
        b.dataQuality = QualityStatus::Fail;  // a record that cannot be conditioned fails the screen
      }
    }
    const std::int64_t id = db.addBlow(b);
    used.insert(b.number);
    SiteBlowSummary summary;  // no result yet: capacity and MQ stay empty
    summary.id = id;
    summary.number = b.number;
    summary.depth_m = b.depth_m;
    out.push_back(summary);
  }
  return out;
}

}  // namespace dm
