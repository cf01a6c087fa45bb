#include "quality/LimitRule.h"

namespace dm {

std::string toString(LimitRule rule) {
  switch (rule) {
    case LimitRule::AtMost:
      return "at_most";
    case LimitRule::AtLeast:
      return "at_least";
    case LimitRule::Within:
      return "within";
  }
  return "at_most";
}

}  // namespace dm
