#pragma once
//! \file SiteSolutionWrite.h
//! One solution to store on a blow of the site (SiteDatabase::replaceSolutions): the blow, the solution and
//! its results row.

#include <cstdint>
#include <optional>

#include "project/Project.h"
#include "site/SiteResult.h"

namespace dm {

struct SiteSolutionWrite {
  std::int64_t blowId = 0;           //!< the blow it belongs to
  ProjectSolution solution;          //!< stored as the project file's solution object
  std::optional<SiteResult> result;  //!< its results row, when it has results
};

}  // namespace dm
