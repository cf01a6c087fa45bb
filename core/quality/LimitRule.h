#pragma once
//! \file LimitRule.h
//! How a data-quality check holds its value against its limit.

#include <string>

namespace dm {

//! The rule of a check: the value passes when it is at most the limit ("too large is bad"), at least the
//! limit ("too small is bad"), or within a band [low, high] about a nominal value (a ratio that should be 1,
//! a time shift that should be 0). Value and limit are always the same kind of number in the same unit.
enum class LimitRule { AtMost, AtLeast, Within };

//! "at_most", "at_least" or "within" (the JSON "rule" of a check).
std::string toString(LimitRule rule);

}  // namespace dm
