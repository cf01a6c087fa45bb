#pragma once
//! \file SitePile.h
//! One pile of a site: its model below the gauges, the hammer and the required capacity.

#include <cstdint>
#include <optional>
#include <string>

#include "pile/PileModel.h"

namespace dm {

struct SitePile {
  std::int64_t id = 0;  //!< row id (0 before it is stored)
  std::string name;     //!< unique in the site
  PileModel pile;       //!< segments, plug and splices; may be empty (not known yet)
  std::string hammer;   //!< make, model, ram weight, as typed
  std::optional<double> requiredCapacity_N;
  std::string notes;
};

}  // namespace dm
