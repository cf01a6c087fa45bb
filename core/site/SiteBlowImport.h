#pragma once
//! \file SiteBlowImport.h
//! Adds records to a site event as blows, numbered and placed by the pile's driving log.
//!
//! Numbers: a record whose blow field is a whole number >= 1 not yet used in the event keeps it (the blow
//! of the drive the monitoring system counted); any other record gets the next number after the event's
//! largest. Depth, blow count and stroke from the driving log, when the pile has one: at the end of drive
//! the depth of blow k of the drive (DrivingLog.h) and the blow count and stroke of its increment; at a
//! restrike or beginning of restrike the final depth of the log (the pile does not move much when it is
//! restruck; a restrike log is not kept). Without a log, or for a blow beyond it, the depth is unknown.

#include <cstdint>
#include <vector>

#include "record/Record.h"
#include "site/SiteBlowSummary.h"

namespace dm {

class SiteDatabase;

class SiteBlowImport {
 public:
  //! Adds \p records (in order, each in its own transaction, screened for data quality when \p screen) to
  //! event \p eventId of \p db; returns the added blows. Throws dm::SiteError for a missing event,
  //! std::invalid_argument for an invalid record.
  static std::vector<SiteBlowSummary> add(SiteDatabase& db, std::int64_t eventId, const std::vector<Record>& records,
                                          const std::vector<std::string>& sourcePaths, bool screen = true);
};

}  // namespace dm
