#include "site/SiteMatchOptions.h"

#include <stdexcept>

namespace dm {

void SiteMatchOptions::validate() const {
  if (every < 1) throw std::invalid_argument("site match: --every must be >= 1");
  if (elements < 3 || elements > 200) throw std::invalid_argument("site match: --elements must be in 3..200");
}

MatchRequest SiteMatchOptions::request() const {
  MatchRequest r;
  r.method = method;
  r.elements = elements;
  return r;
}

}  // namespace dm
