#pragma once
//! \file SiteHeader.h
//! The site of a site database (its one "site" row): name, display units, notes.

#include <string>

#include "units/Units.h"

namespace dm {

struct SiteHeader {
  std::string name;
  units::System units = units::System::SI;  //!< display units (the database itself is SI)
  std::string notes;
};

}  // namespace dm
