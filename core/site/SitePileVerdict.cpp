#include "site/SitePileVerdict.h"

namespace dm {

std::optional<double> SitePileVerdict::capacity_N() const {
  if (!governing || !governing->blow) return std::nullopt;
  return governing->blow->result.capacity_N;
}

std::optional<double> SitePileVerdict::ratio() const {
  const std::optional<double> c = capacity_N();
  if (!c || !requiredCapacity_N) return std::nullopt;
  return *c / *requiredCapacity_N;
}

std::optional<bool> SitePileVerdict::passes() const {
  const std::optional<double> r = ratio();
  if (!r) return std::nullopt;
  return *r >= 1.0;
}

}  // namespace dm
