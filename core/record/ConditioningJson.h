#pragma once
//! \file ConditioningJson.h
//! The drift and calibration options of ConditioningParams as JSON, one form for the project file, match
//! --json and the report: {"zero_line", "final_set_m", "strain_zero_after_blow", "force_calibration",
//! "motion_calibration"}; and what conditioning applied to a blow (zero-line shift, force zero).

#include <string>

#include <nlohmann/json.hpp>

#include "record/BlowSignals.h"
#include "record/Conditioning.h"

namespace dm {

//! The drift and calibration options of \p p (the markers are stored elsewhere).
nlohmann::json driftOptionsToJson(const ConditioningParams& p);
//! Reads the keys of driftOptionsToJson() present in \p j into \p p; \p where names the place in errors
//! (std::invalid_argument: wrong type, unknown zero line). Validates \p p.
void driftOptionsFromJson(const nlohmann::json& j, ConditioningParams& p, const std::string& where);
//! The options plus what they did to \p blow: "zero_line_shift_mps2", "force_zero_N".
nlohmann::json conditioningToJson(const ConditioningParams& p, const BlowSignals& blow);
//! True when \p p changes the signals beyond the markers (a correction or a factor other than 1).
bool hasDriftCorrections(const ConditioningParams& p);
//! One line for summaries and reports: "zero line velocity_zero_at_end (-0.93 m/s^2); strain zero after
//! the blow (12.3 kN); calibration F1 x 0.980", or "no drift or calibration corrections".
std::string describeDriftCorrections(const ConditioningParams& p, const BlowSignals& blow);

}  // namespace dm
