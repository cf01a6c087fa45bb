#include "statics/ResultsTableParams.h"

#include <cmath>
#include <stdexcept>

namespace dm {

void ResultsTableParams::validate() const {
  if (!std::isfinite(perimeter_m) || perimeter_m < 0.0)
    throw std::invalid_argument("results table: the perimeter must be finite and >= 0 (0: not known)");
  if (!std::isfinite(toeArea_m2) || toeArea_m2 < 0.0)
    throw std::invalid_argument("results table: the toe area must be finite and >= 0 (0: not known)");
}

}  // namespace dm
