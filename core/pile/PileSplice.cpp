#include "pile/PileSplice.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dm {

void PileSplice::validate(double pileLength_m) const {
  if (!std::isfinite(depth_m) || depth_m <= 0.0 || depth_m >= pileLength_m)
    throw std::invalid_argument("splice depth must lie inside the pile (0, " + std::to_string(pileLength_m) +
                                ") m, got " + std::to_string(depth_m));
  if (!std::isfinite(slack_m) || slack_m < 0.0)
    throw std::invalid_argument("splice slack must be finite and >= 0, got " + std::to_string(slack_m));
  if (!std::isfinite(tensionLimit_N) || tensionLimit_N < 0.0)
    throw std::invalid_argument("splice tension limit must be finite and >= 0, got " + std::to_string(tensionLimit_N));
}

}  // namespace dm
