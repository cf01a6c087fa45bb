#include "site/SiteCapacityProfile.h"

#include <algorithm>

#include "site/SiteDatabase.h"

namespace dm {

SiteCapacityProfile SiteCapacityProfile::of(const SiteDatabase& db, std::int64_t pileId) {
  const SitePile pile = db.pile(pileId);
  SiteCapacityProfile out;
  out.pileName = pile.name;
  out.requiredCapacity_N = pile.requiredCapacity_N;
  for (const SiteEvent& e : db.events(pileId)) {  // by date: the first end of drive is the initial drive
    if (e.kind != SiteEventKind::EndOfDrive) continue;
    out.eventDate = e.dateTime;
    for (const SiteBlowResult& b : db.blowResults(e.id))
      if (b.depth_m) out.blows.push_back(b);
    break;
  }
  std::stable_sort(out.blows.begin(), out.blows.end(),
                   [](const SiteBlowResult& a, const SiteBlowResult& b) { return *a.depth_m < *b.depth_m; });
  return out;
}

}  // namespace dm
