#pragma once
//! \file JsonNumber.h
//! A double as JSON: the number, or null where it is NaN or infinite (JSON has no such numbers), for every
//! JSON writer of core.

#include <cmath>
#include <nlohmann/json.hpp>

namespace dm {

inline nlohmann::json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace dm
