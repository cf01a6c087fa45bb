#include "quality/QualityStatus.h"

#include <stdexcept>

namespace dm {

std::string toString(QualityStatus status) {
  switch (status) {
    case QualityStatus::Pass:
      return "pass";
    case QualityStatus::Warn:
      return "warn";
    case QualityStatus::Fail:
      return "fail";
  }
  return "fail";
}

QualityStatus qualityStatusFromString(const std::string& text) {
  if (text == "pass") return QualityStatus::Pass;
  if (text == "warn") return QualityStatus::Warn;
  if (text == "fail") return QualityStatus::Fail;
  throw std::invalid_argument("unknown data-quality status \"" + text + "\" (expected pass, warn or fail)");
}

}  // namespace dm
