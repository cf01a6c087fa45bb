#include "SiteSession.h"

#include "DeltaMatchVersion.h"
#include "site/SiteError.h"
#include "site/SiteResult.h"

namespace dm {

SiteSession::SiteSession(const std::string& path)
    : m_db(SiteDatabase::open(path, DM_VERSION_STRING)), m_header(m_db.site()) {}

std::int64_t SiteSession::firstEventWithBlows() const {
  for (const SitePileSummary& p : m_db.listPiles())
    for (const SiteEvent& e : m_db.events(p.id))
      if (e.blowCount > 0) return e.id;
  return 0;
}

void SiteSession::selectEvent(std::int64_t eventId) {
  // The listings carry no event look-up by id; a site has tens to hundreds of piles, each listed by index.
  for (const SitePileSummary& p : m_db.listPiles())
    for (const SiteEvent& e : m_db.events(p.id)) {
      if (e.id != eventId) continue;
      m_blows = m_db.blowSummaries(eventId);
      m_event = e;
      m_pileName = p.name;
      m_hammer = p.hammer;
      m_row = -1;
      return;
    }
  throw SiteError(m_db.path(), "no event with id " + std::to_string(eventId));
}

SiteBlow SiteSession::load(int row) const {
  if (row < 0 || row >= static_cast<int>(m_blows.size()))
    throw SiteError(m_db.path(), "the event has no blow row " + std::to_string(row + 1));
  return m_db.loadBlow(m_blows[static_cast<std::size_t>(row)].id);
}

std::int64_t SiteSession::blowId() const {
  return m_row < 0 || m_row >= static_cast<int>(m_blows.size()) ? 0 : m_blows[static_cast<std::size_t>(m_row)].id;
}

void SiteSession::addSolution(const ProjectSolution& solution, const PileModel& pile) {
  const std::int64_t id = blowId();
  if (id == 0) throw SiteError(m_db.path(), "no blow shown");
  std::optional<SiteResult> result;
  if (solution.hasResults) {
    result = SiteResult::of(solution, pile);
    result->dataQuality = m_blows[static_cast<std::size_t>(m_row)].dataQuality;
  }
  m_db.addSolution(id, solution, result);
  // The one row changed; listing the event again is one query (milliseconds for 10^4 blows, SiteBench).
  m_blows = m_db.blowSummaries(m_event.id);
}

void SiteSession::updateBlow(const ProjectBlow& blow) {
  const std::int64_t id = blowId();
  if (id != 0) m_db.updateBlowEdits(id, blow);
}

}  // namespace dm
