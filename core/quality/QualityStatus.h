#pragma once
//! \file QualityStatus.h
//! Outcome of one data-quality check: pass, warn or fail (ordered, so the worst is the maximum).

#include <string>

namespace dm {

//! Ordered from good to bad: the overall status of a report is the maximum of its checks.
enum class QualityStatus { Pass = 0, Warn = 1, Fail = 2 };

//! "pass", "warn" or "fail".
std::string toString(QualityStatus status);
//! Inverse of toString(); throws std::invalid_argument naming the text.
QualityStatus qualityStatusFromString(const std::string& text);
//! The worse of two statuses.
inline QualityStatus worse(QualityStatus a, QualityStatus b) { return a > b ? a : b; }

}  // namespace dm
