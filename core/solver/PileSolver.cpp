#include "solver/PileSolver.h"

#include <stdexcept>
#include <string>

namespace dm {

const char* toString(PileModelKind kind) {
  switch (kind) {
    case PileModelKind::Lumped:
      return "lumped";
    case PileModelKind::Characteristics:
      return "characteristics";
  }
  return "?";
}

PileModelKind parsePileModelKind(const std::string& name) {
  if (name == "lumped") return PileModelKind::Lumped;
  if (name == "characteristics") return PileModelKind::Characteristics;
  throw std::invalid_argument("pile model '" + name + "': expected 'lumped' or 'characteristics'");
}

}  // namespace dm
