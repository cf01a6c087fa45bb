#include "widgets/DisplayQuantity.h"

#include "units/DisplayUnit.h"

namespace dm {

DisplayQuantity DisplayQuantity::of(units::Quantity quantity) {
  const auto u = units::DisplayUnit::of(quantity);
  return {u.siFactor, u.siLabel, u.usFactor, u.usLabel};
}

double DisplayQuantity::factor(units::System system) const { return system == units::System::US ? usFactor : siFactor; }

QString DisplayQuantity::label(units::System system) const {
  QString text = QString::fromLatin1(system == units::System::US ? usLabel : siLabel);
  text.replace(QStringLiteral("^2"), QStringLiteral("\u00B2"));
  text.replace(QStringLiteral("^3"), QStringLiteral("\u00B3"));
  return text;
}

}  // namespace dm
