#include "widgets/EditEffectsCommand.h"

#include "widgets/InspectionSession.h"

namespace dm {

void EditEffectsCommand::apply(InspectionSession* session, const ModelEffects& effects) {
  session->restoreEffects(effects);
}

bool EditEffectsCommand::identical(const ModelEffects& a, const ModelEffects& b) {
  const auto& x = a.effects();
  const auto& y = b.effects();
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].kind != y[i].kind || x[i].values != y[i].values) return false;
  return true;
}

}  // namespace dm
