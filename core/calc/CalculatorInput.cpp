#include "calc/CalculatorInput.h"

#include <cmath>

namespace dm {

bool CalculatorInput::accepts(double valueSi) const {
  if (!std::isfinite(valueSi) || valueSi > upperSi) return false;
  return lowerInclusive ? valueSi >= lowerSi : valueSi > lowerSi;
}

}  // namespace dm
