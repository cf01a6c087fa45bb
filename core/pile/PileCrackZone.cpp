#include "pile/PileCrackZone.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dm {

void PileCrackZone::validate(double pileLength_m) const {
  if (!std::isfinite(top_m) || !std::isfinite(bottom_m) || top_m < 0.0 || bottom_m > pileLength_m ||
      !(top_m < bottom_m))
    throw std::invalid_argument(
        "crack zone must lie inside the pile, 0 <= top < bottom <= " + std::to_string(pileLength_m) + " m, got " +
        std::to_string(top_m) + " to " + std::to_string(bottom_m) + " m");
  if (!std::isfinite(tensionRatio) || tensionRatio <= 0.0 || tensionRatio > 1.0)
    throw std::invalid_argument("crack zone tension ratio must be in (0, 1], got " + std::to_string(tensionRatio));
}

}  // namespace dm
