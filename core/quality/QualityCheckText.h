#pragma once
//! \file QualityCheckText.h
//! The display form of a data-quality check's value and limit, one wording for `deltamatch-cli check`, the
//! Data quality dock and the PDF report.

#include <string>

#include "quality/QualityCheck.h"

namespace dm {

//! "1.23 ms", "0.95", "18 samples", "12 kHz": a quantity of a check in display form (s as ms, Hz as kHz,
//! ratios and factors as plain numbers, 3 significant digits); "\u2014" (UTF-8) when not finite.
std::string qualityQuantityText(double value, const std::string& unit);
//! The check's value in display form; a ratio held against a band about 1 with three decimals ("1.002").
std::string checkValueText(const QualityCheck& check);
//! The check's limit as the values it allows, in the value's unit: "\u2264 6 samples" (at most),
//! "\u2265 10 kHz" (at least), "0.90 \u2013 1.10" or "\u00b10.25 ms" (within a band); "\u2014" when the check
//! was not judged. UTF-8.
std::string checkLimitText(const QualityCheck& check);

}  // namespace dm
