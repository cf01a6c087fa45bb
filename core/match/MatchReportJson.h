#pragma once
//! \file MatchReportJson.h
//! The documented JSON form of a match result (the `deltamatch-cli match` contract, README). SI units.

#include <nlohmann/json.hpp>

#include "match/BlowMatcher.h"
#include "record/BlowSignals.h"

namespace dm {

//! Keys: precompression_N, impact_time_s, t_max_velocity_s, two_L_over_c_s, impedance_Nspm,
//! shear_total_N, toe_N, shaft_N (dynamic), capacity_N (= shear_total_N + precompression_N, a negative S_p pick
//! counting as 0), toe_capacity_N and shaft_capacity_N (static: with the share of S_p each carries), capacity_range_N,
//! toe_range_N, shaft_range_N, max_damping_N, match_quality, E1_N, E2_N, E3_N, CR1_N, CR2_N, CR3_N,
//! elements_detail [{index, depth_m, S0_N, quake_m, damping_Nspm}], phase {I_N, II_N, IIA_N,
//! III_shear_N, III_max_damping_N, case_rsp_N} (null where a method does not apply), static_curve
//! [[load_N, top_displacement_m], ...], max_top_displacement_m, method, status (in words), termination (MatchStatus
//! identifier), iterations, runtime_s; with model effects also effects [{name, parameters {NAME: value}}].
nlohmann::json matchReportToJson(const MatchReport& report, const BlowSignals& blow);

}  // namespace dm
