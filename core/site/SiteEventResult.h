#pragma once
//! \file SiteEventResult.h
//! One test event of a pile with the blow that stands for it in summaries, exports and the setup chart.
//!
//! The blow rule (representativeBlow()): at the end of drive the last matched blow (the highest number:
//! the pile at its final depth, the resistance the drive ended on); at a restrike or a beginning of
//! restrike the first matched blow (the lowest number: the set-up before the blows remould the soil).

#include <optional>
#include <string>
#include <vector>

#include "site/SiteBlowResult.h"
#include "site/SiteEvent.h"

namespace dm {

struct SiteEventResult {
  std::string pileName;
  SiteEvent event;
  std::optional<SiteBlowResult> blow;  //!< empty: no blow of the event has a result
};

//! The blow of \p blows (by number) that stands for an event of \p kind, by the rule in the file comment.
[[nodiscard]] std::optional<SiteBlowResult> representativeBlow(SiteEventKind kind,
                                                               const std::vector<SiteBlowResult>& blows);

}  // namespace dm
