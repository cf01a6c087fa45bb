#pragma once
//! \file SiteEvent.h
//! One testing event of a pile (end of drive, restrike, beginning of restrike) at a date and time.

#include <cstdint>
#include <string>

#include "site/SiteEventKind.h"

namespace dm {

struct SiteEvent {
  std::int64_t id = 0;  //!< row id (0 before it is stored)
  std::int64_t pileId = 0;
  SiteEventKind kind = SiteEventKind::EndOfDrive;
  std::string dateTime;  //!< ISO-8601 local time: YYYY-MM-DD, YYYY-MM-DDTHH:MM or YYYY-MM-DDTHH:MM:SS
  std::string notes;
  std::int64_t blowCount = 0;     //!< filled when listed; ignored when stored
  std::int64_t matchedCount = 0;  //!< blows with a results row, filled when listed

  //! \p text is one of the ISO-8601 forms of dateTime with a real calendar date and time.
  [[nodiscard]] static bool validDateTime(const std::string& text);
  //! Days from 1970-01-01T00:00 to \p text (one of the forms of dateTime), with the time as a fraction of
  //! a day, so that the difference of two is the time between them in days. Throws std::invalid_argument
  //! for a text that is not a valid dateTime.
  [[nodiscard]] static double days(const std::string& text);
};

}  // namespace dm
