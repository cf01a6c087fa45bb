#include "widgets/ViewUnits.h"

#include <cmath>

namespace dm {

ViewUnits::ViewUnits(units::System s)
    : system(s),
      force(s == units::System::US ? units::kip : units::kN),
      small(s == units::System::US ? units::inch : 1.0e-3),
      depth(s == units::System::US ? units::ft : 1.0),
      velocity(s == units::System::US ? units::ft : 1.0),
      forceName(s == units::System::US ? QStringLiteral("kip") : QStringLiteral("kN")),
      smallName(s == units::System::US ? QStringLiteral("in") : QStringLiteral("mm")),
      depthName(s == units::System::US ? QStringLiteral("ft") : QStringLiteral("m")),
      velocityName(s == units::System::US ? QStringLiteral("ft/s") : QStringLiteral("m/s")) {}

QString ViewUnits::forceText(double n, int digits) const {
  double v = n / force;
  if (std::abs(v) < 0.5 * std::pow(10.0, -digits)) v = 0.0;  // no "-0.0 kN" for a value that rounds to zero
  return QStringLiteral("%1 %2").arg(v, 0, 'f', digits).arg(forceName);
}

}  // namespace dm
