#pragma once
//! \file SiteImportOptions.h
//! Where SiteDatabase::importProject() puts a project's blows: the pile (made when missing) and a new event.

#include <optional>
#include <string>

#include "site/SiteEventKind.h"

namespace dm {

struct SiteImportOptions {
  std::string pileName;
  SiteEventKind kind = SiteEventKind::EndOfDrive;
  std::string dateTime;                      //!< ISO-8601 (SiteEvent::dateTime)
  std::string hammer;                        //!< for a new pile; "" takes the project's site.hammer
  std::optional<double> requiredCapacity_N;  //!< for a new pile
  bool screenQuality = true;                 //!< run the data-quality screen on each record

  //! Throws std::invalid_argument for an empty pile name, a date that is not ISO-8601 or a required
  //! capacity that is not finite and > 0.
  void validate() const;
};

}  // namespace dm
