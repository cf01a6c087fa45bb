#include "quality/QualityCheckText.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dm {

namespace {

const char* const kDash = "\u2014";

//! Display scale and suffix of a check unit.
struct DisplayUnit {
  double scale = 1.0;
  std::string suffix;
};

DisplayUnit displayUnit(const std::string& unit) {
  if (unit == "s") return {1e3, " ms"};
  if (unit == "Hz") return {1e-3, " kHz"};
  if (unit == "ratio" || unit == "factor" || unit.empty()) return {1.0, ""};
  return {1.0, " " + unit};
}

std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

//! A ratio held against a band about 1: three decimals, so 1.002 does not read as 1.
bool bandedRatio(const QualityCheck& c) {
  return c.rule == LimitRule::Within && (c.unit == "ratio" || c.unit == "factor");
}

//! A band end with the fewest decimals (2 to 4) that show it exactly: 0.90, 0.975.
std::string bandEnd(double v) {
  char buf[32];
  for (int decimals = 2; decimals < 4; ++decimals) {
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
    if (std::fabs(std::strtod(buf, nullptr) - v) <= 1e-9 * std::max(1.0, std::fabs(v))) return buf;
  }
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  return buf;
}

}  // namespace

std::string qualityQuantityText(double value, const std::string& unit) {
  if (!std::isfinite(value)) return kDash;
  const DisplayUnit d = displayUnit(unit);
  if (unit == "samples" && value == 1.0) return "1 sample";
  return numberText(value * d.scale) + d.suffix;
}

std::string checkValueText(const QualityCheck& check) {
  if (bandedRatio(check) && std::isfinite(check.value)) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.3f", check.value);
    return buf;
  }
  return qualityQuantityText(check.value, check.unit);
}

std::string checkLimitText(const QualityCheck& check) {
  const DisplayUnit d = displayUnit(check.unit);
  switch (check.rule) {
    case LimitRule::AtMost:
      return std::isfinite(check.limit) ? "\u2264 " + qualityQuantityText(check.limit, check.unit) : kDash;
    case LimitRule::AtLeast:
      return std::isfinite(check.limit) ? "\u2265 " + qualityQuantityText(check.limit, check.unit) : kDash;
    case LimitRule::Within:
      if (!std::isfinite(check.bandLow) || !std::isfinite(check.bandHigh)) return kDash;
      // A band about zero (a time shift) reads best as +-; one about 1 (a ratio) as its two ends.
      if (check.bandLow == -check.bandHigh) return "\u00b1" + numberText(check.bandHigh * d.scale) + d.suffix;
      if (bandedRatio(check)) return bandEnd(check.bandLow) + " \u2013 " + bandEnd(check.bandHigh);
      return numberText(check.bandLow * d.scale) + " \u2013 " + numberText(check.bandHigh * d.scale) + d.suffix;
  }
  return kDash;
}

}  // namespace dm
