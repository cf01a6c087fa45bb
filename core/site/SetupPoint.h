#pragma once
//! \file SetupPoint.h
//! One test event of a pile on the setup chart: when it was, relative to the end of drive, and its capacity.

#include <string>

#include "site/SiteEventKind.h"
#include "site/SiteResult.h"

namespace dm {

struct SetupPoint {
  SiteEventKind kind = SiteEventKind::EndOfDrive;
  std::string dateTime;
  double days = 0.0;   //!< time since the end of drive (SetupAnalysis), days
  int blowNumber = 0;  //!< the event's representative blow (SiteEventResult.h)
  SiteResult result;
};

}  // namespace dm
