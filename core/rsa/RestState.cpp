#include "rsa/RestState.h"

namespace dm {

const char* toString(RestStateTermination t) {
  switch (t) {
    case RestStateTermination::Converged:
      return "converged";
    case RestStateTermination::NoEquilibrium:
      return "no equilibrium";
    case RestStateTermination::IterationLimit:
      return "iteration limit";
  }
  return "?";
}

}  // namespace dm
