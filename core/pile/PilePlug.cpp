#include "pile/PilePlug.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dm {

void PilePlug::validate() const {
  if (!std::isfinite(mass_kg) || mass_kg < 0.0)
    throw std::invalid_argument("plug mass must be finite and >= 0, got " + std::to_string(mass_kg));
  if (!std::isfinite(damping_Nspm) || damping_Nspm < 0.0)
    throw std::invalid_argument("plug damping must be finite and >= 0, got " + std::to_string(damping_Nspm));
}

}  // namespace dm
