#include "batch/SiteBlowRef.h"

#include <charconv>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "site/SiteDatabase.h"
#include "site/SiteError.h"

namespace dm {

namespace {

constexpr std::string_view kSitePrefix = "site:";
constexpr const char* kSiteSyntax = "expected site:FILE.dmsite#PILE/EVENT/BLOW";

}  // namespace

bool SiteBlowRef::isSiteRecord(std::string_view record) { return record.starts_with(kSitePrefix); }

SiteBlowRef SiteBlowRef::parse(const std::string& record, const std::filesystem::path& folder) {
  if (!isSiteRecord(record)) throw std::invalid_argument("not a site: record (" + std::string(kSiteSyntax) + ")");
  const std::string_view spec = std::string_view(record).substr(kSitePrefix.size());
  const std::size_t hash = spec.find('#');
  if (hash == std::string_view::npos)
    throw std::invalid_argument("no '#' after the site file (" + std::string(kSiteSyntax) + ")");
  SiteBlowRef r;
  r.file = std::string(spec.substr(0, hash));
  if (r.file.empty()) throw std::invalid_argument("no site file before '#' (" + std::string(kSiteSyntax) + ")");
  const std::string_view rest = spec.substr(hash + 1);
  const std::size_t lastSlash = rest.rfind('/');
  const std::size_t eventSlash =
      lastSlash == std::string_view::npos || lastSlash == 0 ? std::string_view::npos : rest.rfind('/', lastSlash - 1);
  if (eventSlash == std::string_view::npos)
    throw std::invalid_argument("'" + std::string(rest) + "' after '#' is not PILE/EVENT/BLOW (" +
                                std::string(kSiteSyntax) + ")");
  r.pile = std::string(rest.substr(0, eventSlash));
  if (r.pile.empty()) throw std::invalid_argument("empty pile name (" + std::string(kSiteSyntax) + ")");

  const std::string event(rest.substr(eventSlash + 1, lastSlash - eventSlash - 1));
  const std::size_t at = event.find('@');
  const std::string kind = event.substr(0, at);
  try {
    r.kind = siteEventKindFromString(kind);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("event: ") + e.what() + "; an event is KIND or KIND@DATE");
  }
  if (at != std::string::npos) {
    r.dateTime = event.substr(at + 1);
    if (!SiteEvent::validDateTime(r.dateTime))
      throw std::invalid_argument("event date \"" + r.dateTime +
                                  "\" is not YYYY-MM-DD, YYYY-MM-DDTHH:MM or YYYY-MM-DDTHH:MM:SS");
  }

  const std::string_view blow = rest.substr(lastSlash + 1);
  const auto [end, ec] = std::from_chars(blow.data(), blow.data() + blow.size(), r.blow);
  if (blow.empty() || ec != std::errc() || end != blow.data() + blow.size() || r.blow < 1)
    throw std::invalid_argument("blow '" + std::string(blow) + "' is not a whole number >= 1");

  const std::filesystem::path file(r.file);
  r.sitePath = (file.is_absolute() ? file : folder / file).lexically_normal().string();
  return r;
}

std::string SiteBlowRef::describe() const {
  return "pile " + pile + ", " + toString(kind) + (dateTime.empty() ? "" : " " + dateTime) + " blow " +
         std::to_string(blow);
}

std::int64_t SiteBlowRef::findBlow(const SiteDatabase& db) const {
  const std::int64_t eventId = db.findEvent(pile, kind, dateTime);
  if (const std::optional<std::int64_t> id = db.findBlow(eventId, blow)) return *id;
  const std::vector<SiteBlowSummary> blows = db.blowSummaries(eventId);
  const std::string has = blows.empty()
                              ? "no blows"
                              : std::to_string(blows.size()) + " blows, numbered " +
                                    std::to_string(blows.front().number) + " to " + std::to_string(blows.back().number);
  throw SiteError(db.path(), describe() + ": no such blow (the event has " + has + ")");
}

}  // namespace dm
