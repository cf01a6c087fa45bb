#pragma once
//! \file WarmStart.h
//! Sequence matching's warm-start rule, the one definition for `deltamatch-cli batch` and the GUI's Match
//! all: a blow starts from the previous blow's solution only where that solution is of the same pile and
//! has the soil elements the match asks for; else it starts afresh from the thesis routine.

#include <optional>

#include "pile/PileModel.h"
#include "soil/SoilModel.h"

namespace dm {

//! The start of the next blow's match (MatchRequest::start): \p previousSoil, found on \p previousPile,
//! when it is given, the pile is the same (PileModel::samePileAs: another pile's solution is no warm
//! start) and it has \p elements elements; nullopt otherwise.
inline std::optional<SoilParameters> warmStart(const PileModel& previousPile,
                                               const std::optional<SoilParameters>& previousSoil, const PileModel& pile,
                                               int elements) {
  if (!previousSoil || previousSoil->size() != elements || !previousPile.samePileAs(pile)) return std::nullopt;
  return previousSoil;
}

}  // namespace dm
