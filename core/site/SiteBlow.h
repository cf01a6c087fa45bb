#pragma once
//! \file SiteBlow.h
//! One blow of a site event: where it was struck (depth, blow count, stroke or energy) and the blow as a
//! project holds it (record, markers, conditioning, notes, solutions).

#include <cstdint>
#include <optional>

#include "project/Project.h"
#include "quality/QualityStatus.h"

namespace dm {

struct SiteBlow {
  std::int64_t id = 0;                       //!< row id (0 before it is stored)
  std::int64_t eventId = 0;                  //!< the event it belongs to
  int number = 0;                            //!< blow number, unique in the event, > 0
  std::optional<double> depth_m;             //!< penetration depth of the toe below grade
  std::optional<double> blowsPer025m;        //!< blow count per 0.25 m of penetration
  std::optional<double> stroke_m;            //!< hammer stroke (drop hammers, diesels)
  std::optional<double> energy_J;            //!< rated or measured energy (hydraulic hammers)
  std::optional<QualityStatus> dataQuality;  //!< the record's data-quality screen, when screened
  ProjectBlow blow;                          //!< record, markers, conditioning, notes, embedment, solutions
};

}  // namespace dm
