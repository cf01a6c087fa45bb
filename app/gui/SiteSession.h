#pragma once
//! \file SiteSession.h
//! A site file opened in the workstation (issue #19): the database, the testing event whose blows the
//! navigator lists (their summaries: no record is read) and which of those blows the document shows.
//! Only the shown blow is ever loaded, so that memory does not grow with the site.

#include <cstdint>
#include <string>
#include <vector>

#include "site/SiteBlow.h"
#include "site/SiteBlowSummary.h"
#include "site/SiteDatabase.h"
#include "site/SiteEvent.h"

namespace dm {

//! Owned by the ProjectDocument while a site is open. Every write goes to the file at once (one
//! transaction each): there is nothing to save.
class SiteSession {
 public:
  //! Opens \p path; throws dm::SiteError naming the file (missing, not a site, a newer schema).
  explicit SiteSession(const std::string& path);

  [[nodiscard]] const SiteDatabase& database() const { return m_db; }
  [[nodiscard]] const std::string& path() const { return m_db.path(); }
  [[nodiscard]] const SiteHeader& header() const { return m_header; }
  //! The first event (piles by name, events by date) that has blows; 0 when the site has no blow.
  [[nodiscard]] std::int64_t firstEventWithBlows() const;

  //! Lists the blows of event \p eventId (no blow is shown until setRow()). Throws dm::SiteError when
  //! there is no such event.
  void selectEvent(std::int64_t eventId);
  //! The event listed (id 0 before selectEvent()) and the name of its pile.
  [[nodiscard]] const SiteEvent& event() const { return m_event; }
  [[nodiscard]] const std::string& pileName() const { return m_pileName; }
  [[nodiscard]] const std::string& hammer() const { return m_hammer; }
  //! The blows of the event by number (summaries only).
  [[nodiscard]] const std::vector<SiteBlowSummary>& blows() const { return m_blows; }
  //! Loads blow \p row of the event with its record and solutions (throws what loadBlow() throws).
  [[nodiscard]] SiteBlow load(int row) const;
  //! The blow shown (-1: none) and its row id.
  [[nodiscard]] int row() const { return m_row; }
  void setRow(int row) { m_row = row; }
  [[nodiscard]] std::int64_t blowId() const;

  //! Stores \p solution (with its results found on \p pile) as a new solution of the blow shown and lists
  //! the event again (its R_o and MQ); one transaction.
  void addSolution(const ProjectSolution& solution, const PileModel& pile);
  //! Writes the markers, conditioning, notes and embedment of the blow shown.
  void updateBlow(const ProjectBlow& blow);

 private:
  SiteDatabase m_db;
  SiteHeader m_header;
  SiteEvent m_event;
  std::string m_pileName;
  std::string m_hammer;
  std::vector<SiteBlowSummary> m_blows;
  int m_row = -1;
};

}  // namespace dm
