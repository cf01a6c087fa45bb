#pragma once
//! \file DiagnosisJson.h
//! The JSON contract of `deltamatch-cli diagnose` (README): SI values, effect names of the catalogue.

#include <nlohmann/json.hpp>

#include "diagnose/Diagnosis.h"

namespace dm {

//! baseline_match_quality, windows, candidates (ranked, first round), rounds, chosen, final_match_quality,
//! gap_reduction, explanation, capacity_before_N, capacity_after_N, E1-E3 before and after, the window
//! residuals and the overlay arrays (with \p curves).
nlohmann::json diagnosisToJson(const Diagnosis& d, bool curves = false);

}  // namespace dm
