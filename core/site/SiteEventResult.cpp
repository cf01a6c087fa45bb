#include "site/SiteEventResult.h"

#include <algorithm>

namespace dm {

std::optional<SiteBlowResult> representativeBlow(SiteEventKind kind, const std::vector<SiteBlowResult>& blows) {
  if (blows.empty()) return std::nullopt;
  const auto byNumber = [](const SiteBlowResult& a, const SiteBlowResult& b) { return a.number < b.number; };
  return kind == SiteEventKind::EndOfDrive ? *std::max_element(blows.begin(), blows.end(), byNumber)
                                           : *std::min_element(blows.begin(), blows.end(), byNumber);
}

}  // namespace dm
