#include "site/SiteImportOptions.h"

#include <cmath>
#include <stdexcept>

#include "site/SiteEvent.h"

namespace dm {

void SiteImportOptions::validate() const {
  if (pileName.empty()) throw std::invalid_argument("site import: the pile name is empty");
  if (!SiteEvent::validDateTime(dateTime))
    throw std::invalid_argument("site import: date \"" + dateTime +
                                "\" is not YYYY-MM-DD, YYYY-MM-DDTHH:MM or YYYY-MM-DDTHH:MM:SS");
  if (requiredCapacity_N && !(std::isfinite(*requiredCapacity_N) && *requiredCapacity_N > 0.0))
    throw std::invalid_argument("site import: the required capacity must be finite and > 0");
}

}  // namespace dm
