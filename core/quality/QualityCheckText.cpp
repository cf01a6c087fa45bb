#include "quality/QualityCheckText.h"

#include <cmath>
#include <cstdio>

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

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

}  // namespace

std::string qualityQuantityText(double value, const std::string& unit) {
  if (!std::isfinite(value)) return kDash;
  const DisplayUnit d = displayUnit(unit);
  if (unit == "samples" && value == 1.0) return "1 sample";
  return number(value * d.scale) + d.suffix;
}

std::string checkValueText(const QualityCheck& check) { return qualityQuantityText(check.value, check.unit); }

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
      if (check.bandLow == -check.bandHigh) return "\u00b1" + number(check.bandHigh * d.scale) + d.suffix;
      return number(check.bandLow * d.scale) + " \u2013 " + number(check.bandHigh * d.scale) + d.suffix;
  }
  return kDash;
}

}  // namespace dm
