#pragma once
//! \file SiteBlowRef.h
//! A blow of a site database named by a batch manifest's `record` cell:
//! `site:FILE.dmsite#PILE/EVENT/BLOW`.
//!
//! FILE is the site file, relative to the manifest's folder (or absolute); it ends at the first '#', so it
//! cannot hold one. PILE is the pile's name as stored (it may hold '/' and '#': BLOW and EVENT are the last two
//! '/'-separated parts). EVENT names the test event as `deltamatch-cli site match --event K [--date D]` does:
//! `K` (eod, restrike or bor; the pile must have one event of that kind) or `K@D` (the event of that kind on
//! date D, as stored: YYYY-MM-DD[THH:MM[:SS]]). BLOW is the blow number in the event (>= 1).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "site/SiteEventKind.h"

namespace dm {

class SiteDatabase;

struct SiteBlowRef {
  std::string file;      //!< FILE as written
  std::string sitePath;  //!< FILE resolved against the manifest's folder
  std::string pile;      //!< PILE
  SiteEventKind kind = SiteEventKind::EndOfDrive;
  std::string dateTime;  //!< the D of K@D; "" = the pile's only event of the kind
  int blow = 0;          //!< BLOW

  //! "site:" starts \p record.
  [[nodiscard]] static bool isSiteRecord(std::string_view record);
  //! Parses \p record (`site:FILE#PILE/EVENT/BLOW`), FILE resolved against \p folder. Throws
  //! std::invalid_argument naming the problem (the caller adds the manifest's file and line).
  [[nodiscard]] static SiteBlowRef parse(const std::string& record, const std::filesystem::path& folder);
  //! "pile P, eod blow 3" or "pile P, restrike 2026-05-02 blow 1", for messages.
  [[nodiscard]] std::string describe() const;
  //! The blow's id in \p db. Throws dm::SiteError naming the site and what is missing: the pile, the event
  //! (or several of the kind and no date), the blow (with the event's blow numbers).
  [[nodiscard]] std::int64_t findBlow(const SiteDatabase& db) const;
};

}  // namespace dm
