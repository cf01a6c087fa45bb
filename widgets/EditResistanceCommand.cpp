#include "widgets/EditResistanceCommand.h"

#include "widgets/InspectionSession.h"

namespace dm {

void EditResistanceCommand::apply(InspectionSession* session, const SoilParameters& soil) { session->restore(soil); }

bool EditResistanceCommand::identical(const SoilParameters& a, const SoilParameters& b) {
  return a.size() == b.size() && a.quake_m.size() == b.quake_m.size() &&
         a.damping_Nspm.size() == b.damping_Nspm.size() && a.ultimate_N == b.ultimate_N && a.quake_m == b.quake_m &&
         a.damping_Nspm == b.damping_Nspm;
}

}  // namespace dm
