#include "statics/StaticAnalysisParams.h"

#include <cmath>
#include <stdexcept>

namespace dm {

void StaticAnalysisParams::validate() const {
  if (!std::isfinite(precompression_N) || precompression_N < 0.0)
    throw std::invalid_argument("static analysis: precompression S_p must be finite and >= 0");
  if (!std::isfinite(tensionRatio) || tensionRatio <= 0.0)
    throw std::invalid_argument("static analysis: the tension/compression skin ratio must be finite and > 0");
}

}  // namespace dm
